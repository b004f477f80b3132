#!/bin/sh
# Regenerates the checkpoint cases of the bad-input corpus (run it when the checkpoint, swarm
# state, experiment hash or SFCR change, then commit the files):
#
#   tests/bad-inputs/checkpoint/make_checkpoints.sh build/bin/psfc-optimize
#
# 1. good/checkpoint.json: psfc-optimize stopped after 3 iterations (--stop-after 3) on
#    good/experiment.json, a small bbc7 experiment on a copy of field04 (good/field.json, so
#    that edits of the shipped fields do not change the experiment's hash).
# 2. Each case <name>.json: a copy of it with one fault; <name>.expect: the JSON path the
#    error must name (first line, "-" for none) and a fragment of the message (second line).
set -eu
exe=$(realpath "$1")
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$here"
status=0
"$exe" good/experiment.json --quiet --stop-after 3 --output "$tmp/table.json" --log "$tmp/log.csv" 2>/dev/null || status=$?
[ "$status" = 130 ] || { echo "psfc-optimize did not stop with a checkpoint (status $status)" >&2; exit 1; }
cp "$tmp/table.json.checkpoint.json" good/checkpoint.json
find . -maxdepth 1 \( -name "*.json" -o -name "*.expect" \) ! -name "fuzz-*" -delete  # the fuzzers' finds stay
python3 - <<'PY'
import copy, json

good_text = open("good/checkpoint.json").read()
GOOD = json.loads(good_text)

def case(name, text, path, fragment=None):
    open(name + ".json", "w").write(text)
    open(name + ".expect", "w").write(path + "\n" + (fragment + "\n" if fragment else ""))

def damaged(name, path, fragment, change):
    c = copy.deepcopy(GOOD)
    change(c)
    case(name, json.dumps(c, indent=1) + "\n", path, fragment)

def setter(*keys, value):
    def change(c):
        for k in keys[:-1]:
            c = c[k]
        c[keys[-1]] = value
    return change

def deleter(*keys):
    def change(c):
        for k in keys[:-1]:
            c = c[k]
        del c[keys[-1]]
    return change

half = good_text.rindex(",", 0, len(good_text) // 2) + 1  # cut after a comma: the text just ends
case("truncated", good_text[:half], "-", "end of input")
case("truncated-to-one-byte", good_text[:1], "-", "end of input")
case("empty", "", "-", "the file is empty")
case("not-json", "checkpoint of stage 1\n", "-", "syntax error")
case("not-an-object", "[]\n", "(root)", "expected an object")
damaged("other-experiment", "/experiment_hash", "another experiment",
        setter("experiment_hash", value="sha256:" + "0" * 64))
damaged("hash-not-string", "/experiment_hash", "expected a string", setter("experiment_hash", value=7))
damaged("wrong-format", "/format", "psfc-checkpoint", setter("format", value="psfc-rule-table"))
damaged("wrong-version", "/version", None, setter("version", value=2))
damaged("missing-swarm", "(root)", 'missing required key "swarm"', deleter("swarm"))
damaged("unknown-key", "/resumed", "unknown key", setter("resumed", value=True))
damaged("stage-out-of-range", "/stage", None, setter("stage", value=1))
damaged("stage-negative", "/stage", None, setter("stage", value=-1))
damaged("stages-done-wrong-length", "/stages_done", "one entry per finished stage", setter("stages_done", value=[{}]))
damaged("log-not-string", "/log", "expected a string", setter("log", value=["stage,bbc"]))
damaged("elapsed-negative", "/elapsed_s", None, setter("elapsed_s", value=-1.0))
damaged("table-code-2", "/table/bbcs/7/codes/obs/1", "-1, 0 or 1",
        lambda c: c["table"]["bbcs"][7]["codes"].__setitem__("obs", [1, 2, 0, 0, 0]))
damaged("table-not-object", "/table", "expected an object", setter("table", value="sfcr"))
damaged("swarm-not-object", "/swarm", "swarm state", setter("swarm", value=[1, 2, 3]))
damaged("swarm-wrong-dimension", "/swarm/dimension", "20", setter("swarm", "dimension", value=10))
damaged("swarm-wrong-version", "/swarm/version", None, setter("swarm", "version", value=GOOD["swarm"]["version"] + 1))
damaged("swarm-wrong-format", "/swarm/format", None, setter("swarm", "format", value="pso"))
damaged("swarm-wrong-size", "/swarm/swarm_size", "6", setter("swarm", "swarm_size", value=7))
damaged("swarm-position-not-numeric", "/swarm/positions/2/5", "number",
        lambda c: c["swarm"]["positions"][2].__setitem__(5, "x"))
damaged("swarm-position-outside-box", "/swarm/positions/0/0", "inside the box",
        lambda c: c["swarm"]["positions"][0].__setitem__(0, 7.5))
damaged("swarm-positions-short-row", "/swarm/positions/1", None,
        lambda c: c["swarm"]["positions"].__setitem__(1, c["swarm"]["positions"][1][:19]))
damaged("swarm-missing-velocities", "/swarm/velocities", "missing", deleter("swarm", "velocities"))
damaged("swarm-random-all-zero", "/swarm/random/words", "not all zero", setter("swarm", "random", "words", value=[0, 0, 0, 0]))
damaged("swarm-records-short", "/swarm/records", "one per iteration",
        lambda c: c["swarm"].__setitem__("records", c["swarm"]["records"][:1]))
damaged("swarm-links-wrong-count", "/swarm/links", "6 values",
        lambda c: c["swarm"].__setitem__("links", c["swarm"]["links"][:5]))
damaged("swarm-cache-not-array", "/swarm/cache", None, setter("swarm", "cache", value={}))
c = copy.deepcopy(GOOD)
c["swarm"]["velocities"][0][0] = 12345.5
case("swarm-velocity-nan-raw", json.dumps(c, indent=1).replace("12345.5", "NaN") + "\n", "/swarm/velocities/0/0", "parse error")
c["swarm"]["velocities"][0][0] = 0.0
c["swarm"]["personal_best_fitness"][3] = 12345.5
case("swarm-fitness-1e999", json.dumps(c, indent=1).replace("12345.5", "1e999") + "\n", "/swarm/personal_best_fitness/3", "1e999")
PY
echo "wrote $(ls "$here"/*.expect | wc -l) checkpoint cases"
