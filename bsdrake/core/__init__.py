"""Small shared pieces: the scenario and its strict YAML loader, errors, atomic writes,
portable math and planar poses. Imports nothing else of bsdrake's; every package may import it."""
