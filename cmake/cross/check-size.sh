#!/bin/sh
# Prints the flight core's code size for one target (from `size -t` over the core archive) and
# fails when it outgrows the budget: the core must stay small enough for a 400 Hz task in
# internal flash/IRAM next to Wi-Fi, camera and lwIP. 80 KiB since the core took in the video
# sender (~11 KB, core 0) and the drivers and firmware support (~13 KB, mostly start-up); 86 KiB
# since the task bodies moved in from the firmware (runtime/, the parameter service and
# TextWriter: 4.7 KB on the LX106, code the firmware no longer has); 90 KiB since the inertial
# AHRS's thrust rejection (+1.4 KB on the LX106, whose float arithmetic is library calls), the
# report-frame Madgwick and the video header copy (+2.2 KB in all: 86 611 -> 88 802 bytes); 93 KiB
# after issues 20 and 21 (the scanner's skip loop; reciprocals and an arctangent of the core's own,
# with Newton steps inline where divides were: 91 894 bytes at 76d5cfd) and the battery's grading
# and announcements (+702: 92 596). The control path itself is ~50 KB (docs/firmware.md has the breakdown).
# usage: check-size.sh CORE-SIZE.TXT [TEXT_BUDGET_BYTES]
file=$1
budget=${2:-95232}
[ -f "$file" ] || { echo "error: $file missing (cross build did not run)" >&2; exit 1; }
totals=$(tail -n 1 "$file")
text=$(echo "$totals" | awk '{print $1}')
data=$(echo "$totals" | awk '{print $2}')
bss=$(echo "$totals" | awk '{print $3}')
echo "core size: text=$text data=$data bss=$bss bytes (budget text <= $budget)"
[ "$text" -le "$budget" ] || { echo "error: core text $text > budget $budget" >&2; exit 1; }
# The core keeps its state in objects, not globals: static RAM stays near zero.
[ "$bss" -le 1024 ] || { echo "error: core bss $bss > 1024 bytes of static RAM" >&2; exit 1; }
