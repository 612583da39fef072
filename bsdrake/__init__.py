"""bsdrake: emergent locomotion of a modular brittle-star robot on Drake."""
