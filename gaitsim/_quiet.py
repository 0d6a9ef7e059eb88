"""Import pybullet without its 'pybullet build time' banner on stderr."""
import os
import sys

try:
    _fd = sys.stderr.fileno()
    _saved = os.dup(_fd)
except (AttributeError, OSError, ValueError):  # no real stderr (e.g. some notebooks)
    import pybullet  # noqa: F401
else:
    _null = os.open(os.devnull, os.O_WRONLY)
    os.dup2(_null, _fd)
    try:
        import pybullet  # noqa: F401
    finally:
        os.dup2(_saved, _fd)
        os.close(_saved)
        os.close(_null)
