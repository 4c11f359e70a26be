"""`python -m sim.cli ...` is the same as the `landing-gear` console script."""

import sys

from . import main

sys.exit(main())
