#!/usr/bin/env bash
# Table-driven command-line test: runs every case of a table (format below)
# against the built executables and fails, listing each case that did not
# behave, with its actual exit code, time and stderr.
#
# Usage: run_bad_input.sh --table FILE --bin DIR [--bin DIR2 ...]
#                         [--timeout SECONDS] [--keep] [--expect-failures PREFIX]
#   --bin              directory holding the executables (repeatable, searched in order)
#   --timeout          per-case limit when the case sets none (default 60 s)
#   --keep             keep the scratch directories (printed at the end)
#   --expect-failures  self-test mode: succeed only if exactly the cases whose
#                      name starts with PREFIX fail (there must be some) and
#                      every other case passes (so the harness cannot pass
#                      vacuously)
#
# Table format: one case per line, five columns separated by " | " (a pipe
# with a blank on each side; a regex may use '|' without blanks):
#
#   name | program | exit | expect | command line
#
#   name          unique identifier, no blanks
#   program       executable name, looked up in the --bin directories, or an
#                 absolute path
#   exit          expected exit code (0, 1, 2, ...) or !0 for any non-zero
#                 code, optionally followed by a time limit "<Ns": the case
#                 is killed and fails if it runs longer than N seconds
#   expect        stderr~ERE or stdout~ERE: an extended regex (grep -E) that
#                 must match some line of that stream, or - for none
#   command line  arguments after the program, split like a shell does (single
#                 and double quotes, backslash) but without any expansion.
#                 Leading NAME=value words set environment variables, as in
#                 a shell (e.g. PATH=/nonexistent). Leading @SEED:relpath
#                 words create @OUT@/relpath beforehand, as an earlier run's
#                 result that a failing run must leave intact.
#
# Blank lines and lines starting with '#' are ignored. Placeholders, replaced
# in the command line and in the regex:
#   @OUT@   a fresh, existing, per-case directory holding a sentinel file
#           previous_result.txt (as if an earlier run had written it)
#   @FILE@  a per-case existing regular file with known contents
#   @TMP@   the per-case scratch directory, also the working directory
#
# Checks, for every case:
#   - it ends within its time limit (else: hang) and is not killed by a
#     signal (else: crash);
#   - exit code and regex as in the table;
#   - the sentinel file in @OUT@ and the file @FILE@ are unchanged (nothing
#     already written may be damaged).
# And for every case expected to fail, or that failed:
#   - stderr is exactly one non-empty line "<program>: error: <message>",
#     optionally followed by exactly the hint line "Run with --help for options.";
#   - no new or rewritten *.h5 exists in @OUT@ afterwards and the @SEED:
#     files are intact.
set -uo pipefail

die() { echo "run_bad_input: $*" >&2; exit 2; }

table="" bins=() default_timeout=60 keep=0 selftest=0 fail_prefix=""
while (($#)); do
  case $1 in
    --table) table=${2:?}; shift 2 ;;
    --bin) bins+=("${2:?}"); shift 2 ;;
    --timeout) default_timeout=${2:?}; shift 2 ;;
    --keep) keep=1; shift ;;
    --expect-failures) selftest=1; fail_prefix=${2:?}; shift 2 ;;
    *) die "unknown argument '$1'" ;;
  esac
done
[[ -n $table ]] || die "--table is required"
[[ -r $table ]] || die "cannot read table '$table'"
((${#bins[@]})) || die "at least one --bin is required"
[[ $default_timeout =~ ^[0-9]+([.][0-9]+)?$ ]] || die "bad --timeout '$default_timeout'"
command -v timeout >/dev/null || die "the 'timeout' command (coreutils) is required"

scratch=$(mktemp -d "${TMPDIR:-/tmp}/cdrheo-cli.XXXXXX") || die "cannot create a scratch directory"
if ((keep)); then trap 'echo "run_bad_input: scratch kept in $scratch"' EXIT
else trap 'rm -rf -- "$scratch"' EXIT; fi

sentinel_text="result of an earlier run: must survive every case"
file_text="a regular file that is not a directory: must survive every case"
hint="Run with --help for options."

trim() { local s=$1; s=${s#"${s%%[![:space:]]*}"}; s=${s%"${s##*[![:space:]]}"}; printf '%s' "$s"; }

resolve_program() {
  local p=$1 d
  if [[ $p == /* ]]; then [[ -x $p ]] && { printf '%s' "$p"; return 0; }; return 1; fi
  for d in "${bins[@]}"; do [[ -x $d/$p && -f $d/$p ]] && { printf '%s' "$d/$p"; return 0; }; done
  return 1
}

# Indented copy of a file for the report, at most 20 lines.
show() {
  local f=$1 label=$2 n
  n=$(wc -l <"$f")
  if [[ ! -s $f ]]; then echo "      $label: (empty)"; return; fi
  echo "      $label:"
  head -n 20 "$f" | sed 's/^/        | /'
  [[ $(tail -c 1 "$f" | od -An -c | tr -d ' ') == '\n' ]] || echo "        (no newline at end)"
  ((n > 20)) && echo "        | ... ($n lines)"
}

# Placeholders of the case whose scratch directory is $dir.
subst() { local s=$1; s=${s//@OUT@/$dir/out}; s=${s//@FILE@/$dir/regular_file.txt}; s=${s//@TMP@/$dir/tmp}; printf '%s' "$s"; }

declare -A seen=()
passed=() failed=()
ncases=0 lineno=0 t_all0=$EPOCHREALTIME
while IFS= read -r line || [[ -n $line ]]; do
  lineno=$((lineno + 1))
  line=${line%$'\r'}
  [[ $line =~ ^[[:space:]]*(#|$) ]] && continue
  line=$(trim "$line")
  [[ $line == *" |" ]] && line+=" "  # empty command line
  sep=$'\x1f'
  IFS=$sep read -r -a cols <<<"${line// | /$sep}"
  ((${#cols[@]} == 5 || ${#cols[@]} == 4)) ||
    die "$table:$lineno: expected 5 columns 'name | program | exit | expect | command line', got ${#cols[@]}"
  name=$(trim "${cols[0]}") prog=$(trim "${cols[1]}") exitspec=$(trim "${cols[2]}")
  expect=$(trim "${cols[3]}") cmdline=$(trim "${cols[4]:-}")
  [[ $name =~ ^[A-Za-z0-9_.-]+$ ]] || die "$table:$lineno: bad case name '$name'"
  [[ -z ${seen[$name]:-} ]] || die "$table:$lineno: duplicate case name '$name'"
  seen[$name]=1

  # exit column: CODE or !0, optional "<Ns"
  [[ $exitspec =~ ^(!0|[0-9]+)([[:space:]]+\<([0-9]+([.][0-9]+)?)s)?$ ]] ||
    die "$table:$lineno: bad exit column '$exitspec' (want e.g. '2', '!0' or '1 <5s')"
  want_code=${BASH_REMATCH[1]} limit=${BASH_REMATCH[3]:-$default_timeout}
  # expect column
  if [[ $expect == - ]]; then stream="" regex=""
  elif [[ $expect =~ ^(stdout|stderr)~(.+)$ ]]; then stream=${BASH_REMATCH[1]} regex=${BASH_REMATCH[2]}
  else die "$table:$lineno: bad expect column '$expect' (want stderr~REGEX, stdout~REGEX or -)"; fi

  ncases=$((ncases + 1))
  dir=$scratch/$name
  mkdir -p "$dir/out" "$dir/tmp" || die "cannot create $dir"
  printf '%s\n' "$sentinel_text" >"$dir/out/previous_result.txt"
  printf '%s\n' "$file_text" >"$dir/regular_file.txt"
  cmdline=$(subst "$cmdline") regex=$(subst "$regex")

  # Shell-like word splitting without expansion (xargs understands quotes).
  words=()
  if [[ -n $cmdline ]]; then
    printf '%s' "$cmdline" | xargs printf '%s\0' >"$dir/words" 2>"$dir/words.err" ||
      die "$table:$lineno: cannot split the command line: $(cat "$dir/words.err")"
    mapfile -d '' -t words <"$dir/words"
  fi
  envs=() seeds=()
  while ((${#words[@]})); do
    if [[ ${words[0]} =~ ^[A-Za-z_][A-Za-z0-9_]*= ]]; then envs+=("${words[0]}")
    elif [[ ${words[0]} =~ ^@SEED:(.+)$ ]]; then
      f=${BASH_REMATCH[1]}
      [[ $f != /* && $f != *..* ]] || die "$table:$lineno: @SEED: needs a relative path inside @OUT@, got '$f'"
      seeds+=("$f")
      mkdir -p "$(dirname "$dir/out/$f")" && printf 'earlier result %s\n' "$f" >"$dir/out/$f" ||
        die "cannot create the seed $dir/out/$f"
    else break; fi
    words=("${words[@]:1}")
  done
  is_seed() { local x; for x in "${seeds[@]}"; do [[ $x == "$1" ]] && return 0; done; return 1; }
  seed_intact() { [[ -f $dir/out/$1 ]] && cmp -s "$dir/out/$1" <(printf 'earlier result %s\n' "$1"); }

  problems=()
  code="-" elapsed="0"
  if ! exe=$(resolve_program "$prog"); then
    problems+=("program '$prog' not found in: ${bins[*]}")
    : >"$dir/stdout"; : >"$dir/stderr"
  else
    t0=$EPOCHREALTIME
    { (cd "$dir/tmp" && exec timeout -k 5 "$limit" env "${envs[@]}" "$exe" "${words[@]}") \
        </dev/null >"$dir/stdout" 2>"$dir/stderr"; } 2>/dev/null  # no "Segmentation fault" from bash
    code=$?
    t1=$EPOCHREALTIME
    elapsed=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", b - a }')
    hung=0
    if ((code == 124 || code == 137)) && awk -v e="$elapsed" -v l="$limit" 'BEGIN { exit !(e >= l - 0.05) }'; then
      problems+=("did not finish within ${limit} s (hang or too slow; killed)")
      hung=1  # the other checks would only repeat it
    elif ((code > 128)); then
      problems+=("killed by signal $((code - 128)) ($(kill -l $((code - 128)) 2>/dev/null || echo '?')): crash")
    fi
    if ((hung)); then :
    elif [[ $want_code == !0 ]]; then ((code != 0)) || problems+=("exit code $code, expected non-zero")
    elif ((code != want_code)); then problems+=("exit code $code, expected $want_code"); fi

    if ((hung)); then :
    elif [[ -n $stream ]]; then
      grep -Eq -e "$regex" "$dir/$stream" 2>"$dir/grep.err" ||
        problems+=("$stream does not match /$regex/$([[ -s $dir/grep.err ]] && echo " ($(cat "$dir/grep.err"))")")
    fi

    base=${prog##*/}
    if ((hung)); then :
    elif [[ $want_code != 0 ]] || ((code != 0)); then
      mapfile -t errlines <"$dir/stderr"
      nl=${#errlines[@]}
      if ((nl == 0)); then problems+=("stderr is empty: expected one line '$base: error: ...'")
      else
        first=${errlines[0]}
        [[ $first == "$base: error: "* && -n ${first#"$base: error: "} ]] ||
          problems+=("first stderr line is not of the form '$base: error: <message>'")
        if ((nl == 2)); then
          [[ ${errlines[1]} == "$hint" ]] || problems+=("stderr has 2 lines; the second is not the hint '$hint'")
        elif ((nl > 2)); then problems+=("stderr has $nl lines, expected one error line (plus at most the hint)"); fi
      fi
      # A message cut short (no final newline) is not a clean one-line error.
      if ((nl >= 1)) && [[ $(tail -c 1 "$dir/stderr" | od -An -c | tr -d ' ') != '\n' ]]; then
        problems+=("stderr does not end with a newline")
      fi
      h5=""
      while IFS= read -r f; do
        is_seed "$f" && seed_intact "$f" || h5+="$f "
      done < <(cd "$dir/out" 2>/dev/null && find . -name '*.h5' | sed 's|^\./||')
      [[ -z $h5 ]] || problems+=("after a failure, @OUT@ holds new or rewritten .h5 file(s): $h5")
      for f in "${seeds[@]}"; do
        seed_intact "$f" || problems+=("after a failure, the earlier result @OUT@/$f was removed or modified")
      done
    fi
  fi
  [[ -f $dir/out/previous_result.txt ]] && cmp -s "$dir/out/previous_result.txt" <(printf '%s\n' "$sentinel_text") ||
    problems+=("damaged existing output: @OUT@/previous_result.txt was removed or modified")
  [[ -f $dir/regular_file.txt ]] && cmp -s "$dir/regular_file.txt" <(printf '%s\n' "$file_text") ||
    problems+=("damaged existing file: @FILE@ was removed, replaced or modified")

  if ((${#problems[@]} == 0)); then
    passed+=("$name")
    printf 'ok    %-34s exit %-3s %6s s\n' "$name" "$code" "$elapsed"
  else
    failed+=("$name")
    printf 'FAIL  %-34s exit %-3s %6s s   (%s:%d)\n' "$name" "$code" "$elapsed" "${table##*/}" "$lineno"
    printf '      command: %s' "$( ((${#seeds[@]})) && printf '@SEED:%s ' "${seeds[@]}")$( ((${#envs[@]})) && printf '%s ' "${envs[@]}")$prog"
    ((${#words[@]})) && printf ' %q' "${words[@]}"
    echo
    for p in "${problems[@]}"; do echo "      - $p"; done
    show "$dir/stderr" stderr
    [[ $stream == stdout ]] && show "$dir/stdout" stdout
    leftover=""
    while IFS= read -r f; do
      is_seed "$f" && seed_intact "$f" || leftover+="$f "
    done < <(cd "$dir/out" 2>/dev/null && find . -mindepth 1 -type f ! -name previous_result.txt | sed 's|^\./||')
    [[ -n $leftover ]] && echo "      files left in @OUT@: $leftover"
  fi
done <"$table"

((ncases > 0)) || die "no cases in '$table'"
total=$(awk -v a="$t_all0" -v b="$EPOCHREALTIME" 'BEGIN { printf "%.1f", b - a }')
echo
echo "run_bad_input: ${#passed[@]} of $ncases cases passed, ${#failed[@]} failed (${total} s)"

if ((selftest)); then
  # Self-test: exactly the cases named PREFIX* must fail, all others must pass.
  status=0 nwant=0
  for n in "${passed[@]}"; do
    [[ $n == "$fail_prefix"* ]] && { echo "selftest: case '$n' passed but the harness should have reported it"; status=1; }
  done
  for n in "${failed[@]}"; do
    if [[ $n == "$fail_prefix"* ]]; then nwant=$((nwant + 1))
    else echo "selftest: case '$n' failed but should have passed"; status=1; fi
  done
  ((nwant > 0)) || { echo "selftest: no case named $fail_prefix* was reported"; status=1; }
  ((${#passed[@]} > 0)) || { echo "selftest: no case passed"; status=1; }
  if ((status == 0)); then
    echo "selftest: OK, the harness reported exactly the $nwant $fail_prefix* cases and passed the ${#passed[@]} others"
  else
    echo "selftest: FAILED, the harness does not report bad behaviour reliably"
  fi
  exit $status
fi

if ((${#failed[@]})); then
  echo "run_bad_input: failing cases: ${failed[*]}"
  exit 1
fi
exit 0
