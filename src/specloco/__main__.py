import sys

from specloco.cli import main

sys.exit(main())
