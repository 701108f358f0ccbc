# sim: the simulated world: the seed's stereo rig, the ray-cast renderer, the subsea site, boards.
kinegen_component(sim SOURCES src/scene.cpp DEPENDS vision)
