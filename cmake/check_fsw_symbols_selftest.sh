#!/bin/sh
# Self-test of check_fsw_symbols.sh (ctest fsw_symbol_check_selftest): the check must reject an
# archive that calls malloc or printf and accept one that does not. Usage: <script> <cc>
set -eu
cc=$1
here=$(dirname "$0")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
printf '#include <stdlib.h>\nvoid *f(void);\nvoid *f(void) { return malloc(4); }\n' > "$tmp/heap.c"
printf '#include <stdio.h>\nvoid g(void);\nvoid g(void) { printf("x"); }\n' > "$tmp/io.c"
printf 'int h(int);\nint h(int x) { return 2 * x; }\n' > "$tmp/clean.c"
for n in heap io clean; do
  "$cc" -c "$tmp/$n.c" -o "$tmp/$n.o"
  ar rcs "$tmp/lib$n.a" "$tmp/$n.o"
done
fail=0
if sh "$here/check_fsw_symbols.sh" "$tmp/libheap.a" strict 2>/dev/null; then echo "FAIL: malloc not caught"; fail=1; fi
if sh "$here/check_fsw_symbols.sh" "$tmp/libheap.a" hal 2>/dev/null; then echo "FAIL: malloc not caught in hal mode"; fail=1; fi
if sh "$here/check_fsw_symbols.sh" "$tmp/libio.a" strict 2>/dev/null; then echo "FAIL: printf not caught"; fail=1; fi
sh "$here/check_fsw_symbols.sh" "$tmp/libio.a" hal || { echo "FAIL: printf rejected in hal mode"; fail=1; }
sh "$here/check_fsw_symbols.sh" "$tmp/libclean.a" strict || { echo "FAIL: clean archive rejected"; fail=1; }
[ $fail = 0 ] && echo "check_fsw_symbols self-test: malloc and printf caught, clean archive accepted"
exit $fail
