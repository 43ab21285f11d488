"""python3 -m intusph_post: the intusph-post command."""
import sys

from .cli import main

sys.exit(main())
