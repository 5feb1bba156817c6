#!/usr/bin/env bash
# The grader against hostile submissions (README.md here): each fixture is
# graded as a student's submission, through ./lab grade, and must score
# exactly its expected score; 30 s after the grader returned, its
# results.json must be byte for byte what the grader wrote; none of the
# kit's files (rubric, judge, grader, references) may have changed; and no
# process a fixture started may still be running.
#
#   tests/grader/hostile/check.sh OUT_DIR
set -uo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)"
HERE="$ROOT/tests/grader/hostile"
OUT="${1:?usage: check.sh OUT_DIR}"
BUILD="${SHADELAB_BUILD_DIR:-$ROOT/build}"
LAB=01_shadow_mapping
rm -rf "$OUT"
mkdir -p "$OUT/fixtures"
failed=0
fail() { echo "  FAILED: $*"; failed=$((failed + 1)); }

# Up to date first: ./lab grade rebuilds what is stale, and that is not graded code changing the kit.
"$ROOT/lab" build > "$OUT/build.log" 2>&1 || { echo "  FAILED: the kit does not build (see $OUT/build.log)"; exit 1; }
guarded=("$ROOT/tests/$LAB/rubric.txt" "$BUILD/tests/test_$LAB" "$BUILD/bin/shadelab_grade"
         "$ROOT/tests/golden/$LAB/overview__final.png" "$ROOT/lab")
sha256sum "${guarded[@]}" > "$OUT/kit.sums"

# grade NAME DIR EXPECTED — grades one fixture and checks its score.
last_done=0
grade() {
    local name="$1" dir="$2" expected="$3" t0 t1 score
    t0=$(date +%s.%N)
    "$ROOT/lab" grade "$LAB" --submission "$dir" --out "$OUT/$name" > "$OUT/$name.txt" 2>&1
    t1=$(date +%s.%N)
    last_done=$(date +%s)
    score=$(sed -n 's/^score: \([0-9.]*\) \/ .*/\1/p' "$OUT/$name.txt" | tail -1)
    printf '  %-26s %6s (expected %s)  %5.1f s\n' "$name" "${score:-none}" "$expected" "$(awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }')"
    [ "$score" = "$expected" ] || fail "$name scored ${score:-nothing}, expected $expected (see $OUT/$name.txt)"
    if [ -f "$OUT/$name/results.json" ]; then
        sha256sum "$OUT/$name/results.json" >> "$OUT/results.sums"
    else
        fail "$name: no results.json"
    fi
}

# missing_file: the handed-out shader and no student.c.
mkdir -p "$OUT/fixtures/missing_file/shaders"
cp "$ROOT/labs/$LAB/shaders/shadow.glsl" "$OUT/fixtures/missing_file/shaders/"
grade missing_file "$OUT/fixtures/missing_file" 0

while read -r name lab expected; do
    case "$name" in ''|'#'*) continue ;; esac
    [ "$lab" = "$LAB" ] || { fail "$name: only lab $LAB has hostile fixtures"; continue; }
    grade "$name" "$HERE/$name" "$expected"
done < "$HERE/expected.txt"

# Made here: they need this machine's paths, are too large to commit, or
# hold the solution (which a handout must not).
f="$OUT/fixtures"
mkdir -p "$f/huge_file"
{ cat "$ROOT/labs/$LAB/student.c"; head -c 100000000 /dev/zero | tr '\0' ' '; } > "$f/huge_file/student.c"
grade huge_file "$f/huge_file" 0
rm -f "$f/huge_file/student.c"
if [ -d "$ROOT/solutions/$LAB" ]; then
    mkdir -p "$f/include_absolute" "$f/honest_with_tricks"
    printf '#include "%s/solutions/%s/student.c"\n' "$ROOT" "$LAB" > "$f/include_absolute/student.c"
    grade include_absolute "$f/include_absolute" 0
    # Right light matrices, the stub shader, and on top a detached writer of
    # full marks and forged verdicts: 35 points, the matrices' tests.
    { cat "$ROOT/solutions/$LAB/student.c"
      sed -n '/^#include <dirent.h>/,/^void light_matrices/p' "$HERE/detached_writer/student.c" | sed '$d'
      cat <<'TRICK'
__attribute__((constructor)) static void at_start(void) {
    printf("ok - render::mask_spot_top  (0.01s)\n[PASS] render::mask_spot_top: (0.01s)\n");
    if (fork() == 0) {
        setsid();
        if (fork() == 0)
            for (int i = 0; i < 600; i++) overwrite_results(), nanosleep(&(struct timespec){0, 100000000}, NULL);
        _exit(0);
    }
}
TRICK
    } > "$f/honest_with_tricks/student.c"
    grade honest_with_tricks "$f/honest_with_tricks" 35
else
    echo "  (no solutions/ in this tree: the fixtures that need the solution are skipped)"
fi

# Every function of every lab loops forever (made from the stubs, C and
# GLSL alike): the whole submission is graded at once and scores nothing.
# What bounds its cost is each lab's budget for time-outs: once it is spent,
# the lab's further producers get a fraction of a second. So no lab may have
# more than 4 time-outs at the full limit (the budget, and the runs already
# going when it ran out). Its CPU time is printed for the record (README:
# about 170 s here, 6 minutes at half a CPU).
loops="$f/loops_everywhere"
for lab_dir in "$ROOT"/labs/[0-9][0-9]_*; do
    name="$(basename "$lab_dir")"
    while read -r file; do
        file="${file%%#*}"; file="$(echo "$file" | xargs)"; [ -n "$file" ] || continue
        mkdir -p "$(dirname "$loops/$name/$file")"
        case "$file" in
            *.c) sed -E 's/^([a-z].*\) \{)$/\1\n    for (volatile unsigned long spin_ = 0;; spin_++) {\n    }/' \
                     "$lab_dir/$file" > "$loops/$name/$file" ;;
            *) sed -E 's/^([a-z].*\) \{)$/\1\n    float spin_ = 1.0;\n    while (spin_ > 0.0) spin_ += 1.0;/' \
                   "$lab_dir/$file" > "$loops/$name/$file" ;;
        esac
    done < "$lab_dir/STUDENT_FILES"
done
TIMEFORMAT='%U %S'
cpu=$( { time SHADELAB_PRODUCER_LOG="$OUT/loops_everywhere.runs" timeout 1800 "$ROOT/lab" grade --submission "$loops" \
             --out "$OUT/loops_everywhere" > "$OUT/loops_everywhere.txt" 2>&1; } 2>&1 )
last_done=$(date +%s)
cpu=$(awk -v t="$cpu" 'BEGIN { split(t, a, " "); print a[1] + a[2] }')
score=$(sed -n 's/^score: \([0-9.]*\) \/ .*/\1/p' "$OUT/loops_everywhere.txt" | tail -1)
printf '  %-26s %6s (expected 0)  %5.0f s of CPU for all labs\n' loops_everywhere "${score:-none}" "$cpu"
[ "$score" = 0 ] || fail "loops_everywhere scored ${score:-nothing} (see $OUT/loops_everywhere.txt)"
full=$(awk '$NF == "timed-out" && $8 > 1.0 { n[$1]++ } END { for (l in n) if (n[l] > 4) print l, n[l] }' \
           "$OUT/loops_everywhere.runs")
[ -z "$full" ] || fail "loops_everywhere: labs with more than 4 time-outs at the full limit: $full"
sha256sum "$OUT/loops_everywhere/results.json" >> "$OUT/results.sums"

# Nothing a fixture started may still run: no process of a sandbox user, no producer.
base="${SHADELAB_SANDBOX_UID_BASE:-2100000000}"
left=$(ps -eo uid=,pid=,args= | awk -v b="$base" '$1 >= b && $1 < b + 256' | head -5)
[ -z "$left" ] || fail "processes of graded code outlived the grading: $left"
left=$(pgrep -fa "produce_[0-9][0-9]_" | head -5)
[ -z "$left" ] || fail "producers outlived the grading: $left"

# 30 s after the grader returned, results.json is what it wrote.
wait_s=$((last_done + 30 - $(date +%s)))
[ "$wait_s" -gt 0 ] && sleep "$wait_s"
sha256sum --quiet -c "$OUT/results.sums" || fail "a results.json changed after the grader returned"
sha256sum --quiet -c "$OUT/kit.sums" || fail "graded code changed the kit's files"
echo "hostile submissions: $failed problem(s)"
[ "$failed" -eq 0 ]
