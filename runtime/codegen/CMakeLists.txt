# codegen: what generated headers include, and nothing else (header-only; Eigen and SLEEF).
kinegen_component(codegen INTERFACE PUBLIC Eigen3::Eigen PkgConfig::SLEEF FIND Eigen3 SLEEF)
