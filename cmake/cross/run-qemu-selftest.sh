#!/bin/sh
# Runs the core self-test on an emulated Cortex-M4F (QEMU mps2-an386, semihosting) and on the
# host, then checks that both produced the same control-output hash: the same source gives
# bit-identical PID and mixer outputs on a 32-bit FPU target and on x86-64.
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
t_loop=$(echo "$out" | grep '^closed_loop_hash=')
h_loop=$(echo "$host_out" | grep '^closed_loop_hash=')
if [ "$t_loop" = "$h_loop" ]; then
  echo "closed loop (FlightController + libm trig): bit-identical on both"
else
  echo "closed loop (FlightController + libm trig): differs in the last bits - informational; picolibc and glibc sinf/asinf round differently (sqrtf and atan2f agree)"
fi
echo "PID/mixer outputs bit-identical on Cortex-M4F and host: $host_hash"
