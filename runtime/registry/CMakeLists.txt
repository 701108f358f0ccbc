# registry: the robots compiled into this build, chosen at run time by name or file.
kinegen_component(registry SOURCES src/registry.cpp DEPENDS io PRIVATE $<BUILD_INTERFACE:kinegen_robots>)
