#!/usr/bin/env bash
# check_symbols.sh NM OBJECT: fails if the object (pure_headers.cpp) defines or references a
# heap, exception or RTTI symbol, or lacks the instantiations it makes (so it cannot pass empty).
set -euo pipefail
nm=$1 object=$2
symbols=$("$nm" "$object" | awk '{print $NF}')
heap='malloc|calloc|realloc|free|aligned_alloc|posix_memalign|memalign|valloc|pvalloc|_Zn[wa].*|_Zd[la].*'
exceptions='__cxa_(throw|allocate_exception|free_exception|begin_catch|end_catch|rethrow|bad_cast|bad_typeid)'
exceptions+='|__gxx_personality_v0|_Unwind_Resume|_ZSt[0-9]+__throw_.*'
rtti='_ZTI.*|_ZTS.*|__dynamic_cast'
forbidden=$(grep -Ex "$heap|$exceptions|$rtti" <<<"$symbols" || true)
if [ -n "$forbidden" ]; then
  echo "heap, exception or RTTI symbols in $(basename "$object"):"
  while read -r s; do printf '  %s  (%s)\n' "$s" "$(c++filt "$s")"; done <<<"$forbidden"
  exit 1
fi
defined=$("$nm" -C --defined-only "$object")
for want in 'incontact::SkillController<incontact::SkillSpec<float, 10, 100, 3> >::step(' \
            'incontact::SkillController<incontact::SkillSpec<double, 15, 200, 6> >::load(' \
            'incontact::port::Session<incontact::port::SkillRate<incontact::port::SkillClient<incontact::SkillController<incontact::SkillSpec<float, 10, 100, 3> > > > >::step(' \
            'incontact::port::Limits<float>::apply(' \
            'incontact::learn::Trainer<6, 15, 100, 400, 4>::train(' \
            'incontact::pure::training(' 'incontact::pure::model_files(' 'incontact::pure::remote_cycles('; do
  if ! grep -qF -- "$want" <<<"$defined"; then
    echo "missing instantiation in $(basename "$object"): $want"
    exit 1
  fi
done
echo "$(basename "$object"): $(wc -l <<<"$symbols") symbols, none for the heap, exceptions or RTTI"
