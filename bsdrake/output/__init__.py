"""What bsdrake draws and saves for people: plots, diagrams rendered to SVG, Meshcat
replays. Imports bsdrake.core and bsdrake.robot only."""
