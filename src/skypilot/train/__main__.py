"""``python -m skypilot.train`` = ``skypilot train`` (the entry point torchrun starts)."""

import sys

from skypilot.cli import main

if __name__ == "__main__":
    sys.exit(main(["train", *sys.argv[1:]]))
