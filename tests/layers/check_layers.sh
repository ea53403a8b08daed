#!/usr/bin/env bash
# check_layers.sh ROOT: every #include of a project header respects the layers of
# docs/architecture.md. Each folder below may include only the layers named for it:
#   core < learn;  core < port < host < app;  core, port < sim < krc < experiment < sim/cli
# A quoted include without the incontact/ prefix must name a file of the including file's own
# folder (or a generated .inc), without "..". Every source under core/, port/ and sim/ must lie in a listed
# folder, so that a new folder cannot go unchecked. Prints each violation; exit 1 if any.
set -uo pipefail
root=${1:?usage: check_layers.sh ROOT}

rules=(
  "core/include core"
  "core/src core"
  "core/learn core learn"
  "port/include core port"
  "port/src core port"
  "port/host core learn port host"
  "port/app core learn port host app"
  "sim/include core port sim ode"
  "sim/src core port sim ode"
  "sim/krc core port sim krc"
  "sim/experiment core port host sim krc experiment"
  "sim/cli core learn port host app sim krc experiment"
)

violations=0
complain() { echo "$1"; violations=$((violations + 1)); }

# The layer an include names: core, learn, port, host, app, sim, krc, experiment, ode, local
# (a quoted name without a folder prefix) or none (the standard library, Eigen, the OS).
layer_of() {
  local name=$1
  case "$name" in
    '<ode/'*) echo ode ;;
    ?incontact/learn/*) echo learn ;;
    ?incontact/port/*) echo port ;;
    ?incontact/host/*) echo host ;;
    ?incontact/app/*) echo app ;;
    ?incontact/sim/*) echo sim ;;
    ?incontact/krc/*) echo krc ;;
    ?incontact/experiment/*) echo experiment ;;
    ?incontact/*/*) echo unknown ;;
    ?incontact/*) echo core ;;
    '"'*) echo local ;;
    *) echo none ;;
  esac
}

for rule in "${rules[@]}"; do
  read -r folder allowed <<<"$rule"
  [ -d "$root/$folder" ] || continue
  while IFS= read -r hit; do
    file=${hit%%:*}
    rest=${hit#*:}
    line=${rest%%:*}
    name=$(sed -E 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*([<"][^>"]*[>"]).*/\1/' <<<"${rest#*:}")
    layer=$(layer_of "$name")
    where="${file#"$root"/}:$line"
    case "$layer" in
      none) ;;
      local)
        local_name=${name//\"/}
        if [[ "$local_name" == *..* ]]; then
          complain "$where: includes $name, a path out of its own folder"
        elif [[ "$local_name" != *.inc && ! -f "$(dirname "$file")/$local_name" ]]; then
          complain "$where: includes $name, not a file of its own folder"
        fi ;;
      *)
        if [[ " $allowed " != *" $layer "* ]]; then
          complain "$where: includes $name ($layer); $folder may include: $allowed"
        fi ;;
    esac
  done < <(grep -rnE '^[[:space:]]*#[[:space:]]*include' "$root/$folder" \
             --include='*.hpp' --include='*.cpp' --include='*.in' --include='*.h')
done

# Sources outside every listed folder.
while IFS= read -r file; do
  rel=${file#"$root"/}
  covered=0
  for rule in "${rules[@]}"; do
    folder=${rule%% *}
    [[ "$rel" == "$folder"/* ]] && covered=1 && break
  done
  [ "$covered" -eq 1 ] || complain "$rel: in no folder of the layer table (tests/layers/check_layers.sh)"
done < <(cd "$root" && find core port sim -type f \( -name '*.hpp' -o -name '*.cpp' -o -name '*.in' -o -name '*.h' \) \
           2>/dev/null | sed "s|^|$root/|")

if [ "$violations" -ne 0 ]; then
  echo "$violations layer violations"
  exit 1
fi
echo "layers: every include of core/, port/ and sim/ respects the table"
