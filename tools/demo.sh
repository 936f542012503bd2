#!/usr/bin/env bash
# The main job: the thesis's scenario suite in parallel with the review videos of every crash
# test (the overview of the whole run and a 10x slow-motion close-up of the impact, from the
# scenario files' `video:`), the thesis's figures of every run, and the report page of it all.
set -euo pipefail
build=${1:-build}
out=${LTSIM_RESULTS:-results}
status=0
"$build/ltsim" batch scenarios --video --plots --report -o "$out" || status=$?
echo "demo: results in $out/: index.html (open it in a browser), results.csv, one folder per run"
echo "      (summary.json, log.csv, main.png, control.png, impact.png; video.mp4 and impact.mp4"
echo "      for the crash tests)"
exit $status
