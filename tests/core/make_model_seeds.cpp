// Writes the model-file fuzzer seeds: make_model_seeds tests/fuzz/corpus/model_file
#include <cstdio>
#include <string>
#include "incontact/model_file.hpp"
#include "random_model.hpp"
using namespace incontact;
template <class Spec> void write(const char* path, std::uint64_t seed) {
  Random rng(seed);
  Model<Spec> m = test::random_model<Spec>(rng, 40);
  static char buf[1 << 20];
  std::size_t n = 0;
  save_model(m, buf, sizeof buf, n);
  FILE* f = std::fopen(path, "wb"); std::fwrite(buf, 1, n, f); std::fclose(f);
}
int main(int, char** argv) {
  std::string d = argv[1];
  write<SkillSpec<double, 2, 64, 3>>((d + "/n2_f3.model").c_str(), 1);
  write<SkillSpec<double, 2, 64, 6>>((d + "/n2_f6.model").c_str(), 2);
  write<SkillSpec<double, 3, 64, 3>>((d + "/n3_f3.model").c_str(), 3);
}
