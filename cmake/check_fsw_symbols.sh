#!/bin/sh
# Fails (exit 1) if a flight-software archive references a forbidden symbol.
#   strict: the malloc family, stdio, clocks, process control (everything outside fsw/hal)
#   hal:    the malloc family only (hal/ may touch the OS)
# Usage: check_fsw_symbols.sh <archive.a> strict|hal
set -eu
lib=$1; mode=$2
heap='malloc|calloc|realloc|free|aligned_alloc|posix_memalign|memalign|valloc|pvalloc|strdup|strndup|reallocarray'
os='printf|fprintf|vfprintf|sprintf|snprintf|puts|fputs|putchar|fopen|fclose|fwrite|fread|time|clock|clock_gettime|gettimeofday|nanosleep|usleep|sleep|exit|abort|system|socket|read|write'
case $mode in
  strict) pat="^($heap|$os)(@.*)?$" ;;
  hal)    pat="^($heap)(@.*)?$" ;;
  *) echo "check_fsw_symbols: unknown mode $mode" >&2; exit 2 ;;
esac
bad=$(nm -u "$lib" 2>/dev/null | awk '{print $NF}' | grep -E "$pat" | sort -u || true)
if [ -n "$bad" ]; then
  echo "FLIGHT-CODE RULE VIOLATION in $(basename "$lib") ($mode): references" $bad >&2
  exit 1
fi
exit 0
