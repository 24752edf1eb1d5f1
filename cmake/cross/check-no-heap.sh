#!/bin/sh
# Fails when an object, archive or ELF defines or references a heap allocator: the flight core
# must not allocate (no malloc/new after, or during, initialisation) and must not throw.
# usage: check-no-heap.sh NM FILE
nm_tool=$1
file=$2
bad=$("$nm_tool" "$file" 2>/dev/null | grep -E ' (U|T|W|t) (malloc|calloc|realloc|free|_malloc_r|_free_r|_Znw[jm]|_Zna[jm]|_ZdlPv|_ZdaPv|_ZnwjRKSt9nothrow_t|_ZnwmRKSt9nothrow_t|__cxa_allocate_exception|__cxa_throw|__cxa_guard_acquire)$' | sort -u)
if [ -n "$bad" ]; then
  echo "error: $file uses the heap or exceptions:" >&2
  echo "$bad" >&2
  exit 1
fi
exit 0
