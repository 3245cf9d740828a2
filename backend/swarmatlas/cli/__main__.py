import sys

from swarmatlas.cli import main

sys.exit(main())
