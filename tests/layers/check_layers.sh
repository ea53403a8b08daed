#!/usr/bin/env bash
# check_layers.sh ROOT: every #include of a project header respects the layers of
# docs/architecture.md. Each folder below may include only the layers named for it:
#   core < learn;  core < port < host < app, python;  core, port < sim < krc < experiment < sim/cli
# A quoted include without the incontact/ prefix must name a file of the including file's own
# folder (or a generated .inc), without "..". Every source under core/, port/ and sim/ must lie
# in a listed folder, so that a new folder cannot go unchecked. Prints each violation; exit 1
# if any.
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
  "port/python core learn port host"
  "sim/include core port sim ode"
  "sim/src core port sim ode"
  "sim/krc core port sim krc"
  "sim/experiment core port host sim krc experiment"
  "sim/cli core learn port host app sim krc experiment"
)

violations=0
complain() { echo "$1"; violations=$((violations + 1)); }

# One awk pass per folder: the layer each include names (core, learn, port, host, app, sim,
# krc, experiment, ode; a quoted name without a folder prefix is local; the standard library,
# Eigen and the OS are none of these) against the folder's allowed layers.
check_folder() {  # check_folder FOLDER ALLOWED...
  local folder=$1; shift
  grep -rnE '^[[:space:]]*#[[:space:]]*include' "$root/$folder" \
      --include='*.hpp' --include='*.cpp' --include='*.in' --include='*.h' |
  awk -v root="$root/" -v folder="$folder" -v allowed=" $* " '
    {
      file = $0; sub(/:.*/, "", file)
      rest = substr($0, length(file) + 2); line = rest; sub(/:.*/, "", line)
      text = substr(rest, length(line) + 2)
      if (!match(text, /[<"][^>"]*[>"]/)) next
      name = substr(text, RSTART, RLENGTH)
      where = substr(file, length(root) + 1) ":" line
      layer = "none"
      if (name ~ /^<ode\//) layer = "ode"
      else if (name ~ /^.incontact\/(learn|port|host|app|sim|krc|experiment)\//) {
        layer = substr(name, 12); sub(/\/.*/, "", layer)
      } else if (name ~ /^.incontact\/[^\/]*\//) layer = "unknown"
      else if (name ~ /^.incontact\//) layer = "core"
      else if (name ~ /^"/) layer = "local"
      if (layer == "none") next
      if (layer == "local") {
        bare = substr(name, 2, length(name) - 2)
        dir = file; sub(/\/[^\/]*$/, "", dir)
        if (bare ~ /\.\./) print where ": includes " name ", a path out of its own folder"
        else if (bare !~ /\.inc$/ && (getline probe < (dir "/" bare)) < 0) print where ": includes " name ", not a file of its own folder"
        close(dir "/" bare)
        next
      }
      if (index(allowed, " " layer " ") == 0) {
        list = allowed; gsub(/^ | $/, "", list)
        print where ": includes " name " (" layer "); " folder " may include: " list
      }
    }'
}

for rule in "${rules[@]}"; do
  read -r folder allowed <<<"$rule"
  [ -d "$root/$folder" ] || continue
  while IFS= read -r report; do complain "$report"; done < <(check_folder "$folder" $allowed)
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
