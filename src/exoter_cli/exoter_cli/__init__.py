"""The `exoter` command: :mod:`.main` (entry point), :mod:`.commands` (one module per
subcommand), :mod:`.plots` (the figures), :mod:`.bench` (the benchmarks)."""
