"""Reading helpers shared by the results scripts (check-readme-numbers.py, make-table4.py)."""
import os
import sys

MAX_BYTES = 64 << 20  # no evaluation JSON or README is near this; a larger file is not one
PROGRAM = os.path.splitext(os.path.basename(sys.argv[0]))[0]


def die(message):
    """Bad input: one line on stderr, exit 2."""
    print(f"{PROGRAM}: {message}", file=sys.stderr)
    sys.exit(2)


def read_text(path):
    """The text of a regular file of bounded size; anything else (missing, a FIFO, a device,
    unreadable, not UTF-8) is bad input."""
    try:
        if not os.path.isfile(path):
            die(f"{path} is not a regular file")
        if os.path.getsize(path) > MAX_BYTES:
            die(f"{path} is larger than {MAX_BYTES >> 20} MiB")
        with open(path, encoding="utf-8") as f:
            return f.read()
    except (OSError, UnicodeDecodeError) as e:
        die(f"cannot read {path}: {e}")
