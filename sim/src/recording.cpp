#include "incontact/sim/recording.hpp"

#include <cstdio>

#include "incontact/number_text.hpp"

namespace incontact::sim {

void append_number(std::string& out, double v) {
  const NumberText text(v);
  out.append(text.begin(), text.end());
}

bool write_demonstration_csv(const std::string& path, const std::vector<DemoSample>& samples,
                             bool with_torque, std::string& error) {
  std::string text = with_torque ? "t,x,y,z,qw,qx,qy,qz,fx,fy,fz,tx,ty,tz\n" : "t,x,y,z,qw,qx,qy,qz,fx,fy,fz\n";
  for (const DemoSample& s : samples) {
    append_number(text, s.t);
    for (int i = 0; i < 3; ++i) text += ',', append_number(text, s.pose.position[i]);
    for (int i = 0; i < 4; ++i) text += ',', append_number(text, s.pose.orientation[i]);
    const int n = with_torque ? 6 : 3;
    for (int i = 0; i < n; ++i) text += ',', append_number(text, s.wrench[i]);
    text += '\n';
  }
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) {
    error = path + ": cannot open for writing";
    return false;
  }
  bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  ok = (std::fclose(f) == 0) && ok;
  if (!ok) error = path + ": write failed";
  return ok;
}

}  // namespace incontact::sim
