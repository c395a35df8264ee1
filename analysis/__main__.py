import sys

from .make_all import main

sys.exit(main())
