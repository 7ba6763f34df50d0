"""``python -m zenav.cli``: the ``zenav`` command, for processes started without the script."""

from zenav.cli import app

app()
