"""python -m app: the robodyn command."""

import sys

from app.cli import main

sys.exit(main())
