# registry: the robots compiled into this build, chosen at run time by name or file.
kinegen_component(registry SOURCES src/registry.cpp DEPENDS io PRIVATE kinegen_robots)
# The compiled-in robots' headers are needed only to build the registry; the
# target goes with it into the export set (with no include path outside the build).
install(TARGETS kinegen_robots EXPORT kinegen_registryTargets)
