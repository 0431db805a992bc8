"""Regenerate docs/results.md: every measurement of issue 6 (reproduction, ablation, the
paper's open problems, baselines), from run folders it writes under runs/report/.

    .venv/bin/python tools/report.py                 # seeds 1000-1019, every study
    .venv/bin/python tools/report.py --seeds 1000-1004 --out /tmp/results.md   # a quick look

Rerunning skips complete runs and resumes half-done ones, so an interrupted report continues.
The logic lives in gtsom_nav.report (tested); this is its command line.
"""

import sys

from gtsom_nav.report import main

if __name__ == "__main__":
    sys.exit(main())
