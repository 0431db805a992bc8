"""``python -m gtsom_nav``: the ``gtsom-nav`` command line."""

from gtsom_nav.cli import console_main

console_main()
