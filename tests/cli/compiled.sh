#!/usr/bin/env bash
# compiled.sh CLI SOURCE_DIR OUT: `blockflow run --compiled`, `compile` and
# `--compiled-library` against the interpreter (docs/compiled.md), in a
# cache of its own: the logs are the same bytes; the first run compiles,
# the second loads; a missing compiler is a warning and the interpreter's
# result; a library for another diagram is refused with exit 2.
set -u
cli=$1; src=$2; out=$3
mkdir -p "$out"
export BLOCKFLOW_CACHE_DIR
BLOCKFLOW_CACHE_DIR=$(mktemp -d /tmp/blockflow_cache_XXXXXX)
trap 'rm -rf "$BLOCKFLOW_CACHE_DIR"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
d=$src/diagrams/fig3_smc_leso.yaml
ode4=(--set solver.type=ode4 --set solver.h=1e-3)

"$cli" run "$d" --out "$out/interp.csv" --quiet || fail "interpreted run"
first=$("$cli" run "$d" --compiled --out "$out/compiled.csv" 2>&1) || fail "compiled run: $first"
grep -q "^compiled: .* compiled in .* into $BLOCKFLOW_CACHE_DIR/[0-9a-f]\{32\}\.so$" <<<"$first" || fail "no compile: $first"
cmp "$out/interp.csv" "$out/compiled.csv" || fail "compiled CVODE log differs"
second=$("$cli" run "$d" --compiled --out "$out/compiled2.csv" 2>&1) || fail "second run: $second"
grep -q "^compiled: .* loaded from $BLOCKFLOW_CACHE_DIR/" <<<"$second" || fail "second run compiled again: $second"
cmp "$out/interp.csv" "$out/compiled2.csv" || fail "cached log differs"

"$cli" run "$d" "${ode4[@]}" --out "$out/interp4.csv" --quiet || fail "interpreted ode4"
"$cli" run "$d" "${ode4[@]}" --compiled --out "$out/compiled4.csv" --quiet || fail "compiled ode4"
cmp "$out/interp4.csv" "$out/compiled4.csv" || fail "compiled ode4 log differs"

# Four processes compiling the same diagram into one empty cache at once:
# each runs compiled and right, and the cache holds one whole library and
# nothing half-written.
race=$BLOCKFLOW_CACHE_DIR/race
pids=()
for i in 1 2 3 4; do
  BLOCKFLOW_CACHE_DIR=$race "$cli" run "$d" "${ode4[@]}" --compiled --out "$out/race$i.csv" > "$out/race$i.txt" 2>&1 &
  pids+=($!)
done
for i in 1 2 3 4; do
  wait "${pids[$((i - 1))]}" || fail "racing process $i: $(cat "$out/race$i.txt")"
  grep -q "^compiled: " "$out/race$i.txt" || fail "racing process $i ran interpreted: $(cat "$out/race$i.txt")"
  cmp "$out/interp4.csv" "$out/race$i.csv" || fail "racing process $i: the log differs"
done
[ "$(ls "$race" | grep -c '\.so$')" = 1 ] || fail "the race left: $(ls "$race")"
[ "$(ls "$race" | grep -c 'tmp')" = 0 ] || fail "the race left temporary files: $(ls "$race")"

# No compiler: one warning, exit 0, the interpreter's log.
nocc=$(BLOCKFLOW_CXX=/nonexistent/c++ BLOCKFLOW_CACHE_DIR=$BLOCKFLOW_CACHE_DIR/other "$cli" run "$d" --compiled \
       --out "$out/nocc.csv" 2>&1) || fail "without a compiler: $nocc"
[ "$(grep -c 'warning: cannot compile the diagram, so it runs interpreted: the compiler /nonexistent/c++ could not be run' <<<"$nocc")" = 1 ] \
  || fail "no single warning: $nocc"
cmp "$out/interp.csv" "$out/nocc.csv" || fail "fallback log differs"

# blockflow compile, and running with its library.
"$cli" compile "$d" -o "$out/fig3.so" --source "$out/fig3.cc" | grep -q "^wrote .*fig3.so: " || fail "compile"
grep -q "blockflow_compiled_rhs" "$out/fig3.cc" || fail "no source"
"$cli" run "$d" --compiled-library "$out/fig3.so" --out "$out/lib.csv" --quiet || fail "run with the library"
cmp "$out/interp.csv" "$out/lib.csv" || fail "library log differs"
# Another structure (the pid diagram) refuses it; so does a file that is not one.
bad=$("$cli" run "$src/diagrams/examples/pid_msd.yaml" --compiled-library "$out/fig3.so" --out "$out/x.csv" 2>&1)
[ $? = 2 ] || fail "another diagram's library: exit not 2: $bad"
grep -q "another diagram structure" <<<"$bad" || fail "no reason: $bad"
bad=$("$cli" run "$d" --compiled-library "$src/diagrams/fig3_smc_leso.yaml" --out "$out/x.csv" 2>&1)
[ $? = 2 ] || fail "a YAML file as library: exit not 2: $bad"
grep -q "not a loadable library" <<<"$bad" || fail "no reason: $bad"

# A sweep and a tune compiled: the same files, and one library for all
# their runs.
sweep_cache=$BLOCKFLOW_CACHE_DIR/sweep
"$cli" sweep "$src/examples/fig3_gains.sweep.yaml" --threads 2 --out "$out/sweep.csv" --quiet > /dev/null || fail "sweep"
BLOCKFLOW_CACHE_DIR=$sweep_cache "$cli" sweep "$src/examples/fig3_gains.sweep.yaml" --threads 2 --compiled \
  --out "$out/sweep_compiled.csv" --quiet > /dev/null || fail "compiled sweep"
cmp "$out/sweep.csv" "$out/sweep_compiled.csv" || fail "compiled sweep summary differs"
[ "$(ls "$sweep_cache"/*.so | wc -l)" = 1 ] || fail "the sweep compiled more than one library: $(ls "$sweep_cache")"
cat > "$out/small.tune.yaml" <<TUNE
file_format: 1
name: small
diagram: $d
t_end: 2
tune:
  ctrl.k: [0.5, 20]
  observer.omega_o: [10, 400]
objective:
  - {itae: plant.angles, reference: ref.y, control: ctrl.u, w1: 1, w2: 0.01}
abc: {colony_size: 4, max_cycles: 2, seed: 1}
TUNE
"$cli" tune "$out/small.tune.yaml" --threads 2 --out-dir "$out/tune_i" --quiet > /dev/null || fail "tune"
tune_cache=$BLOCKFLOW_CACHE_DIR/tune
BLOCKFLOW_CACHE_DIR=$tune_cache "$cli" tune "$out/small.tune.yaml" --threads 2 --compiled --out-dir "$out/tune_c" \
  --quiet > /dev/null || fail "compiled tune"
[ "$(ls "$tune_cache"/*.so | wc -l)" = 1 ] || fail "the tune compiled more than one library: $(ls "$tune_cache")"
for f in "$out"/tune_i/*; do
  case $f in *.png|*.svg) continue ;; esac
  # The overlay's comment names its own directory.
  sed "s|/tune_c/|/tune_i/|g" "$out/tune_c/$(basename "$f")" | cmp "$f" - || fail "compiled tune: $(basename "$f") differs"
done

# A --set value is read at run time, not inlined: two values, one library,
# each run's log the interpreter's.
set_cache=$BLOCKFLOW_CACHE_DIR/set
for k in 30 60; do
  BLOCKFLOW_CACHE_DIR=$set_cache "$cli" run "$d" "${ode4[@]}" --set observer.omega_o=$k --compiled --out "$out/set$k.csv" \
    --quiet || fail "compiled run with observer.omega_o=$k"
  "$cli" run "$d" "${ode4[@]}" --set observer.omega_o=$k --out "$out/set${k}_i.csv" --quiet || fail "run with observer.omega_o=$k"
  cmp "$out/set${k}_i.csv" "$out/set$k.csv" || fail "compiled run with observer.omega_o=$k differs"
done
cmp -s "$out/set30.csv" "$out/set60.csv" && fail "observer.omega_o changed nothing"
[ "$(ls "$set_cache"/*.so | wc -l)" = 1 ] || fail "two --set values compiled two libraries: $(ls "$set_cache")"

# The shipped diagram tests pass compiled.
"$cli" test --compiled "$src/diagrams/tests" > "$out/tests.txt" 2>&1 || { cat "$out/tests.txt"; fail "diagram tests compiled"; }
echo ok
