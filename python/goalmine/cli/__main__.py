"""``python -m goalmine.cli``: the same as the ``goalmine`` script."""

from goalmine.cli import main

main()
