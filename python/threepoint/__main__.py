"""python -m threepoint: the same as the `threepoint` command."""

import sys

from .cli import main

sys.exit(main())
