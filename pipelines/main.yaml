# The main job: the method (beyondcse.yaml) on the built-in scene, hidden
# targets included. See beyondcse.yaml for the program.
extends: beyondcse.yaml
name: main
description: The method on the built-in scene (oracle reasoner, true event track until track recovery lands).
