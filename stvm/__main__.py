import sys

from stvm.cli import main

sys.exit(main())
