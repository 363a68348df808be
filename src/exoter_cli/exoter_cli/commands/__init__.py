"""The subcommands of `exoter`, one module each with ``add_commands(subparsers)``."""
