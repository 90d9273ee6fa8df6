# The 3D worlds (plugins/odeworld/README.md): ODE physics, OSMesa rendering, their tests and
# benchmark. libOSMesa exports the GL 3.3 entry points itself (GL_GLEXT_PROTOTYPES).
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

advat_plugin(advat_odeworld SOURCES odeworld.cc scene.cc renderer.cc
             LIBS PkgConfig::ODE PkgConfig::OSMESA)

advat_test(odeworld_test SOURCES odeworld_test.cc LIBS advat_odeworld advat_rewards)

advat_bench(ode_bench SOURCES ${PROJECT_SOURCE_DIR}/bench/ode_bench.cc LIBS advat_odeworld)
