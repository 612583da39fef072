"""The robot's LeafSystems, one per file: module state machines, sequencer, servo
references, touch sensors. Imports bsdrake.core and bsdrake.robot.fsm only."""
