"""The `bsdrake` command line, one module per command group, and the one way entry points
report errors. May import every package of bsdrake; only __main__ and the studies import it."""
