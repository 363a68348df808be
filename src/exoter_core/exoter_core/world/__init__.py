"""The world: what only the simulation knows (pybullet, the soil, the drives, the ground, the
course laid out as terrain, the scene a viewer draws). Nothing onboard imports it."""
