#!/usr/bin/env bash
# known_bugs.sh quick|full OUT LAB... — grades each lab's known bugs and
# correct variants (tests/LAB/mutants/*.patch, built by the target
# shadelab_mutants into build/tests/mutants/LAB/) and says whether the
# grader tells them apart. Run by ./lab test (quick) and ./lab test --mutants
# (full); needs BUILD (the build directory), ROOT (the kit) and JOBS.
#
#   quick  a bug is graded on the first test its header says must fail
#          (--only): the cheapest test that catches it, and proof enough. A
#          bug it misses is graded in full, to show what got through.
#   full   every bug and variant on every test: each bug must fail every
#          test its header names; the report shows which tests catch it, the
#          score it keeps and the score distribution per lab; a major bug
#          (`# major: yes`) must lose at least 25% of the points.
#
# Either way a variant is graded in full and must keep full marks, and the
# tests that catch a bug must show a hint or message that names the place
# of the bug (`# place:`). Exit status 0 when all of that holds, 1 when not,
# 2 for a malformed patch header. OUT/report.md gets the table of catch
# rates; OUT/LAB/STEM/ each grade's output.
set -uo pipefail

: "${BUILD:?BUILD must name the build directory}" "${ROOT:?ROOT must name the kit}"
JOBS="${JOBS:-2}"

# header FILE KEY — the value of `# KEY: value` in a patch's header.
header() { sed -n "s/^# $2:[[:space:]]*//p" "$1" | head -1; }

# grade_one LAB STEM MODE OUT — one grade of one mutant (run in parallel).
grade_one() {
    local lab="$1" stem="$2" mode="$3" out="$4" patch="$ROOT/tests/$1/mutants/$2.patch" only=()
    local dir="$out/$lab/$stem"
    mkdir -p "$dir"
    if [ "$mode" = quick ] && [[ "$stem" == bug_* ]]; then
        only=(--only "$(header "$patch" must-fail | awk '{ print $1 }')")
    fi
    # The kit's own code, so the lab's mutants may share one shader cache.
    "$BUILD/bin/shadelab_grade" --out "$dir" --summary "$dir/summary.tsv" --title "$lab $stem" \
        --producer-cache "$out/cache/$lab" \
        --lab "$lab" "$BUILD/tests/test_$lab" "$ROOT/tests/$lab/rubric.txt" \
        --producer "$BUILD/tests/mutants/$lab/produce_${lab}__$stem" --producer-root "$ROOT" "${only[@]}" \
        >"$dir/grade.txt" 2>&1
    [ -s "$dir/summary.tsv" ] || { echo "grader error" >"$dir/error"; return 0; }
}

if [ "${1:-}" = --one ]; then
    shift
    grade_one "$@"
    exit 0
fi

mode="${1:?usage: known_bugs.sh quick|full OUT LAB...}" out="${2:?OUT}"
shift 2
[ "$mode" = quick ] || [ "$mode" = full ] || { echo "known_bugs.sh: mode is quick or full, not $mode" >&2; exit 2; }
rm -rf "$out"
mkdir -p "$out"

for lab in "$@"; do mkdir -p "$out/cache/$lab" && chmod 1777 "$out/cache/$lab"; done

# Check every header first: a suite that cannot be read proves nothing.
jobs_file="$out/jobs"
: >"$jobs_file"
bad=0
for lab in "$@"; do
    rubric="$ROOT/tests/$lab/rubric.txt"
    for patch in "$ROOT/tests/$lab/mutants/"*.patch; do
        [ -e "$patch" ] || continue
        stem="$(basename "$patch" .patch)" rel="tests/$lab/mutants/$stem.patch"
        if [[ "$stem" == bug_* ]]; then
            [ -n "$(header "$patch" bug)" ] || { echo "$rel: no '# bug: what the mistake is' line" >&2; bad=1; }
            [ -n "$(header "$patch" place)" ] || { echo "$rel: no '# place: FUNCTION' line" >&2; bad=1; }
            tests="$(header "$patch" must-fail)"
            [ -n "$tests" ] || { echo "$rel: no '# must-fail: suite::test ...' line" >&2; bad=1; }
            for t in $tests; do
                grep -q "^[[:space:]]*$t[[:space:]]*|" "$rubric" ||
                    { echo "$rel: must-fail names $t, which tests/$lab/rubric.txt does not list" >&2; bad=1; }
            done
        elif [[ "$stem" == variant_* ]]; then
            [ -n "$(header "$patch" variant)" ] ||
                { echo "$rel: no '# variant: what differs' line" >&2; bad=1; }
        else
            echo "$rel: name it bug_NAME.patch or variant_NAME.patch" >&2; bad=1
        fi
        echo "$lab $stem" >>"$jobs_file"
    done
done
[ "$bad" = 0 ] || exit 2

# Two graders at a time (each runs two tests at a time): the machine stays busy
# while one of them waits on a producer's start.
export BUILD ROOT
xargs -r -P "$JOBS" -L1 sh -c 'exec "$0" --one "$1" "$2" "$3" "$4"' "$0" <<<"$(sed "s|\$| $mode $out|" "$jobs_file")"

# A bug that its must-fail tests missed is graded in full, to show what got through.
missed=()
while read -r lab stem; do
    [[ "$stem" == bug_* ]] && [ "$mode" = quick ] || continue
    s="$out/$lab/$stem/summary.tsv"
    [ -s "$s" ] && ! awk -F'\t' '$3 == "pass"' "$s" | grep -q . && continue
    missed+=("$lab $stem")
done <"$jobs_file"
if [ ${#missed[@]} -gt 0 ]; then
    printf '%s\n' "${missed[@]}" | sed "s|\$| full $out|" | xargs -r -P "$JOBS" -L1 sh -c 'exec "$0" --one "$1" "$2" "$3" "$4"' "$0"
fi

# ---- the report
failed=0
report="$out/report.md"
{
    echo "| lab | known bugs caught | variants at full marks | bugs' scores (min / median / max) |"
    echo "| --- | --- | --- | --- |"
} >"$report"
for lab in "$@"; do
    nbugs=0 caught=0 nvar=0 full=0 scores=()
    echo
    echo "$lab"
    while read -r l stem; do
        [ "$l" = "$lab" ] || continue
        patch="$ROOT/tests/$lab/mutants/$stem.patch" s="$out/$lab/$stem/summary.tsv"
        if [ ! -s "$s" ]; then
            echo "  FAIL  $stem: the grader gave no result (see $out/$lab/$stem/grade.txt)"
            failed=1
            [[ "$stem" == bug_* ]] && nbugs=$((nbugs + 1)) || nvar=$((nvar + 1))
            continue
        fi
        score=$(awk -F'\t' '{ s += $4; m += $5 } END { printf "%.3g/%.3g", s, m }' "$s")
        pct=$(awk -F'\t' '{ s += $4; m += $5 } END { printf "%d", (m > 0 ? 100 * s / m + 0.5 : 0) }' "$s")
        caught_by=$(awk -F'\t' '$3 == "fail" { printf "%s%s", n++ ? " " : "", $2 }' "$s")
        if [[ "$stem" == variant_* ]]; then
            nvar=$((nvar + 1))
            if [ -z "$caught_by" ] && awk -F'\t' '$3 == "unselected" { bad = 1 } END { exit bad }' "$s"; then
                full=$((full + 1))
                echo "  ok    $stem: $score — $(header "$patch" variant)"
            else
                failed=1
                echo "  FAIL  $stem: a correct variant scored $score; failed: $caught_by"
                echo "        ($(header "$patch" variant))"
            fi
            continue
        fi
        nbugs=$((nbugs + 1))
        must="$(header "$patch" must-fail)" place="$(header "$patch" place)" why=""
        [ "$mode" = full ] || must="${must%% *}"
        for t in $must; do
            awk -F'\t' -v t="$t" '$2 == t && $3 == "fail" { f = 1 } END { exit !f }' "$s" ||
                why="$why $t passed;"
        done
        # The text a student sees for the must-fail tests names the place.
        hint=no
        awk -F'\t' -v must=" $must " -v place="$place" \
            'index(must, " " $2 " ") && $3 == "fail" && index($6, place) { f = 1 } END { exit !f }' "$s" && hint=yes
        [ "$hint" = yes ] || why="$why the hint and message of $must do not name $place;"
        [ "$mode" = full ] && [ -z "$caught_by" ] && why="$why it keeps full marks;"
        [ "$mode" = full ] && scores+=("$pct")
        if [ "$mode" = full ] && [ "$(header "$patch" major)" = yes ] && [ "$pct" -gt 75 ]; then
            why="$why a major bug keeps $pct% of the points (at most 75%);"
        fi
        if [ -z "$why" ]; then
            caught=$((caught + 1))
            echo "  ok    $stem: caught by $caught_by; the hint names $place$([ "$mode" = full ] && echo "; keeps $score")"
        else
            failed=1
            echo "  FAIL  $stem:$why"
            echo "        ($(header "$patch" bug); tests that failed: ${caught_by:-none}; score $score)"
        fi
    done <"$jobs_file"
    dist="—"
    if [ ${#scores[@]} -gt 0 ]; then
        dist=$(printf '%s\n' "${scores[@]}" | sort -n | awk '{ a[NR] = $1 } END { printf "%d%% / %d%% / %d%%", a[1], a[int((NR + 1) / 2)], a[NR] }')
    fi
    [ "$mode" = full ] || dist="(./lab test --mutants)"
    rate=$([ "$nbugs" -gt 0 ] && echo "$((100 * caught / nbugs))%" || echo "—")
    echo "  $lab: $caught of $nbugs known bugs caught ($rate), $full of $nvar variants at full marks"
    [ "$nbugs" -ge 10 ] && [ "$nvar" -ge 3 ] ||
        { echo "  FAIL  $lab has $nbugs known bugs and $nvar variants: it needs at least 10 and 3"; failed=1; }
    echo "| $lab | $caught / $nbugs | $full / $nvar | $dist |" >>"$report"
done
echo
echo "table: $report"
exit $failed
