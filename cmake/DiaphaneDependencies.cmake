# All third-party packages, found once. Every one is a Debian 12 package installed by
# scripts/install-deps.sh. Third-party headers are marked SYSTEM so their warnings stay theirs.
find_package(Threads REQUIRED)
find_package(glm REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(DCMTK REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OPENJPEG REQUIRED IMPORTED_TARGET libopenjp2)
find_package(assimp REQUIRED)
# File I/O modules for core; the rendering modules are for bench/ only (the VTK peer of the
# render benchmark), never for core or render. CommonSystem must be named for Debian's VTK to link.
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonSystem CommonExecutionModel
  IOGeometry IOPLY IOLegacy IOXML FiltersCore
  RenderingCore RenderingOpenGL2 RenderingVolume RenderingVolumeOpenGL2)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Test LinguistTools)
