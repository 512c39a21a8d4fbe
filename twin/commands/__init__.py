"""One module per `twin` subcommand.

Each module defines ``register(subparsers)`` that adds its parser and sets
``func=run`` where ``run(args) -> int``. Heavy imports (pydrake, torch) stay inside
``run`` so that ``twin --help`` is fast.
"""

# In the order `twin --help` lists them.
COMMANDS = ("show", "perceive", "plan", "run", "bench", "experiences", "calibrate", "doctor")
