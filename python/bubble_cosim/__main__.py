import sys

from .sweep import main

if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] == "sweep":
        del sys.argv[1]
    sys.exit(main())
