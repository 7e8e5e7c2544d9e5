#!/usr/bin/env bash
# Regenerates every file in tests/golden/out/ from a given polybound binary:
#
#     tests/golden/regen.sh path/to/polybound
#
# then review the change with `git diff --stat tests/golden/out` and `git diff`.
# See tests/golden/README.md. This script and tests/golden.rs implement the same logic
# (keep them in step):
#
# * A case is a line `NAME<TAB>INPUT<TAB>ARGS` of tests/golden/cases.txt (the fast tier, run
#   by `cargo test --test integration golden::`) or tests/golden/cases-slow.txt (the slow tier, run when
#   GOLDEN_SLOW=1); blank lines and lines starting with `#` are skipped. ARGS are split at
#   spaces; INPUT `-` means no input argument. The command is `polybound ARGS... INPUT`,
#   run from the repository root.
# * `{out}` in an argument stands for OUTDIR/NAME (a scratch directory); the file the
#   argument names after substitution is stored as out/NAME.file if polybound wrote it.
# * Normalisation, of stdout and stderr only: the text OUTDIR/NAME becomes `{out}`, and
#   `"seconds":NUMBER` (the timing in `check --batch` lines) becomes `"seconds":"<t>"`.
# * stdin is /dev/null. out/NAME.stdout holds stdout; out/NAME.meta holds `exit=N` (or
#   `exit=signal N`) and a newline, then stderr.
set -euo pipefail

if [[ $# -ne 1 ]]; then
    echo "usage: $0 POLYBOUND_BINARY" >&2
    exit 2
fi
bin=$(realpath "$1")
[[ -x $bin ]] || { echo "$0: $bin is not an executable" >&2; exit 2; }

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
cd "$root"
golden=tests/golden
out=$golden/out
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

rm -rf "$out"
mkdir -p "$out"
set -f # no globbing when ARGS are split

declare -A seen
count=0
start=$SECONDS
for manifest in "$golden/cases.txt" "$golden/cases-slow.txt"; do
    [[ -f $manifest ]] || continue
    lineno=0
    while IFS= read -r line || [[ -n $line ]]; do
        lineno=$((lineno + 1))
        [[ -z ${line//[[:space:]]/} || $line == \#* ]] && continue
        IFS=$'\t' read -r name input args <<<"$line"
        if [[ -z ${name:-} || -z ${input:-} || -z ${args:-} || $args == *$'\t'* ]]; then
            echo "$manifest:$lineno: want NAME<TAB>INPUT<TAB>ARGS: $line" >&2
            exit 2
        fi
        if [[ ! $name =~ ^[A-Za-z0-9._-]+$ ]]; then
            echo "$manifest:$lineno: bad case name '$name'" >&2
            exit 2
        fi
        if [[ -n ${seen[$name]:-} ]]; then
            echo "$manifest:$lineno: duplicate case name '$name'" >&2
            exit 2
        fi
        seen[$name]=1

        prefix=$scratch/$name
        argv=()
        written=
        for a in $args; do
            if [[ $a == *'{out}'* ]]; then
                a=${a//\{out\}/$prefix}
                written=$a
            fi
            argv+=("$a")
        done
        [[ $input != - ]] && argv+=("$input")

        set +e
        "$bin" "${argv[@]}" </dev/null >"$scratch/stdout" 2>"$scratch/stderr"
        rc=$?
        set -e
        if ((rc > 128)); then code="signal $((rc - 128))"; else code=$rc; fi

        normalise() {
            GOLDEN_OUT="$prefix" perl -pe \
                's/\Q$ENV{GOLDEN_OUT}\E/{out}/g; s/"seconds":[-+0-9.eE]+/"seconds":"<t>"/g'
        }
        normalise <"$scratch/stdout" >"$out/$name.stdout"
        { printf 'exit=%s\n' "$code"; normalise <"$scratch/stderr"; } >"$out/$name.meta"
        if [[ -n $written && -f $written ]]; then
            mv "$written" "$out/$name.file"
        fi
        count=$((count + 1))
    done <"$manifest"
done
echo "regenerated $count cases into $out in $((SECONDS - start)) s" >&2
