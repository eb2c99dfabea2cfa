"""python3 -m avsim.campaign: the avsim-campaign command."""
import sys

from .cli import main

sys.exit(main())
