"""``python -m symco_sumo`` = ``symco``."""

import sys

from symco_sumo.commands import main

sys.exit(main())
