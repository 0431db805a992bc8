"""``python -m gtsom_nav``: the ``gtsom-nav`` command line."""

import sys

from gtsom_nav.cli import main

sys.exit(main())
