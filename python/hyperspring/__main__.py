"""``python -m hyperspring``: the same command line as the ``hyperspring`` entry point."""
import sys

from .cli import main

sys.exit(main())
