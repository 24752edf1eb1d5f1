#!/bin/sh
# Runs the core self-test on an emulated Cortex-M4F (QEMU mps2-an386, semihosting) and on the
# host, then checks that both produced the same hashes: the same source gives bit-identical PID
# and mixer outputs, and bit-identical closed-loop flights (truth estimator and the flight's
# own inertial AHRS), on a 32-bit FPU target and on x86-64. The flights can agree because the
# control step calls no libm function (docs/core.md, "Divides and square roots"): picolibc's
# and glibc's asinf differed in the last bit when the step still took pitch from asin.
# usage: run-qemu-selftest.sh QEMU TARGET.ELF HOST_SELFTEST
qemu=$1
elf=$2
host=$3
out=$(timeout 120 "$qemu" -M mps2-an386 -cpu cortex-m4 -semihosting-config enable=on,target=native \
      -display none -monitor none -serial none -kernel "$elf" 2>&1)
rc=$?
echo "--- Cortex-M4F (QEMU) ---"
echo "$out"
[ $rc -eq 0 ] || { echo "error: self-test on Cortex-M4F failed (exit $rc)" >&2; exit 1; }
host_out=$("$host" 2>&1) || { echo "$host_out"; echo "error: host self-test failed" >&2; exit 1; }
target_hash=$(echo "$out" | grep '^control_hash=' | tail -n 1)
host_hash=$(echo "$host_out" | grep '^control_hash=' | tail -n 1)
echo "--- host ---"
echo "$host_out" | grep -E '_hash='
[ -n "$target_hash" ] || { echo "error: no control_hash line from the target" >&2; exit 1; }
if [ "$target_hash" != "$host_hash" ]; then
  echo "error: PID/mixer outputs differ between Cortex-M4F ($target_hash) and host ($host_hash)" >&2
  exit 1
fi
for name in closed_loop_hash estimator_loop_hash; do
  t_loop=$(echo "$out" | grep "^$name=")
  h_loop=$(echo "$host_out" | grep "^$name=")
  [ -n "$t_loop" ] || { echo "error: no $name line from the target" >&2; exit 1; }
  if [ "$t_loop" != "$h_loop" ]; then
    echo "error: closed-loop flight differs between Cortex-M4F ($t_loop) and host ($h_loop)" >&2
    exit 1
  fi
  echo "closed loop bit-identical on both: $h_loop"
done
echo "PID/mixer outputs bit-identical on Cortex-M4F and host: $host_hash"
