"""The gaitsim command line: parse, call the library, print. Exit codes: 0 ok, 1 failed run, 2 bad input."""
from __future__ import annotations

import typer

from gaitsim_cli.animate_cmd import animate
from gaitsim_cli.classify_cmd import classify
from gaitsim_cli.run_cmd import run
from gaitsim_cli.sweep_cmd import sweep

app = typer.Typer(add_completion=False, no_args_is_help=True,
                  help="Quadruped gaits emerging from CPGs with leg-loading feedback (Fukuoka et al. 2015).")
app.command()(run)
app.command()(classify)
app.command()(sweep)
app.command()(animate)

if __name__ == "__main__":
    app()
