"""Robustness: worlds (scenario overlays and seeded samples), running a library across
them, the robust library and its repertoire. Imports every package but cli."""
