# The demo's build (preset demo, what `toolchain/dev demo` builds), timed on its own: from
# scratch in a fresh clone. Its executable refuses a model shape it was not built for, by name.
demo_refuses_other_shapes() {
  local out
  out=$("$(cli)" export --model fixtures/models/synthetic_press.model --out "$ROOT/build/demo/refused.hpp" 2>&1) && return 1
  grep -q "this build exports states 10 15; force dimension 3" <<<"$out" || { echo "$out"; return 1; }
}
if timed_build build_demo; then
  record_check "demo build refuses a 4-state model by name" demo_refuses_other_shapes
else
  record_check "build preset demo" false
fi
