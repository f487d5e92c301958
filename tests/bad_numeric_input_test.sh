#!/bin/sh
# Bad numeric input for `mtmr realize` (docs/robustness.md): each file must be
# rejected with exit status 2 and a located "FILE:LINE:COL: message" on
# stderr, and nothing on stdout.
#   usage: bad_numeric_input_test.sh path/to/mtmr
set -u
MTMR=$1
DIR=$(mktemp -d "${TMPDIR:-/tmp}/mtmr_bad_numeric.XXXXXX")
trap 'rm -rf "$DIR"' EXIT
failures=0
count=0

# expect NAME MESSAGE_SUBSTRING YAML
expect() {
  name=$1
  message=$2
  file="$DIR/$name.yaml"
  printf '%s' "$3" > "$file"
  count=$((count + 1))
  "$MTMR" realize "$file" > "$DIR/out" 2> "$DIR/err"
  status=$?
  first=$(head -n 1 "$DIR/err")
  if [ "$status" -ne 2 ]; then
    echo "FAIL $name: exit $status, expected 2; stderr: $first"
    failures=$((failures + 1))
  elif ! printf '%s\n' "$first" | grep -Eq "^$file:[0-9]+:[0-9]+: "; then
    echo "FAIL $name: message not located as FILE:LINE:COL: $first"
    failures=$((failures + 1))
  elif ! printf '%s\n' "$first" | grep -Fq -- "$message"; then
    echo "FAIL $name: message lacks '$message': $first"
    failures=$((failures + 1))
  elif [ -s "$DIR/out" ]; then
    echo "FAIL $name: wrote to stdout"
    failures=$((failures + 1))
  else
    echo "ok   $name: $first"
  fi
}

expect nan_coordinate "finite" 'robots: [{id: v1, start: [.nan, 0]}]
tasks: []
'
expect infinite_coordinate "finite" 'robots: [v1]
targets: [{id: t, position: [0, .inf]}]
tasks: []
'
expect negative_infinite_value "finite" 'robots: [v1]
tasks:
  - constraints: [{instance: "G(v1)", value: [-.inf, 0]}]
'
expect negative_range "must be positive" 'robots: [v1]
targets: [{id: t, position: [1, 1]}]
tasks:
  - {type: monitor, robot: v1, target: t, range: -5}
'
expect negative_radius "must not be negative" 'robots: [{id: v1, radius: -1}]
tasks: []
'
expect polygon_not_simple "simple" 'robots: [v1]
obstacles:
  - {id: w, polygon: [[0, 0], [2, 2], [2, 0], [0, 2]]}
tasks: []
'
expect polygon_two_vertices "obstacle w" 'robots: [v1]
obstacles:
  - {id: w, polygon: [[0, 0], [1, 0]]}
tasks: []
'
expect hole_outside_polygon "hole 0" 'robots: [v1]
obstacles:
  - {id: w, polygon: [[0, 0], [4, 0], [4, 4], [0, 4]],
     holes: [[[10, 10], [11, 10], [11, 11]]]}
tasks: []
'
expect at_names_nothing "is not a declared" 'robots: [a, b]
tasks:
  - {type: centroid, robots: [a, b], at: base}
'
expect workspace_min_above_max "min must be below max" 'workspace: {min: [10, 0], max: [0, 10]}
robots: [v1]
tasks: []
'
expect monitor_without_range "range" 'robots: [{id: v1, start: [0, 0]}]
targets: [{id: t1, position: [5, 0]}]
tasks:
  - {id: m1, type: monitor, robot: v1, target: t1}
'
expect relay_without_range "range" 'robots: [{id: v1, start: [0, 0]}, {id: v2, start: [9, 0]}, {id: r, start: [4, 1]}]
tasks:
  - {id: r1, type: relay, robot: r, between: [v1, v2]}
'
expect target_without_position "position" 'robots: [{id: v1, start: [0, 0]}]
targets: [t1]
tasks:
  - {id: m1, type: monitor, robot: v1, target: t1, range: 3}
'

echo "$((count - failures))/$count bad numeric inputs rejected as expected"
[ "$failures" -eq 0 ]
