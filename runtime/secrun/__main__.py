"""``python -m secrun``: the ``secrun`` console script, for an environment whose scripts folder is not on
the PATH (the same process set-up as :mod:`secrun.cli.__main__`)."""

from secrun.cli.__main__ import main

if __name__ == "__main__":
    main()
