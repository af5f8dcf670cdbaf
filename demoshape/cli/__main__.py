"""``python -m demoshape.cli``: the ``demoshape`` command without its console script (the dev-server helper uses it)."""

import sys

from demoshape.cli import main

sys.exit(main())
