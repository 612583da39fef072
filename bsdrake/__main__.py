"""Run the bsdrake command line: python -m bsdrake."""

import sys

from bsdrake.cli.main import main

sys.exit(main())
