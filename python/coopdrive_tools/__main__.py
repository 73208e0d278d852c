"""python -m coopdrive_tools <command> ...: the `coopdrive` command (cli) with this interpreter."""
import sys

from coopdrive_tools.cli import main

sys.exit(main())
