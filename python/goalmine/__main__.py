"""``python -m goalmine``: the command line, as the ``goalmine`` script (child processes use it)."""

from goalmine.cli import main

main()
