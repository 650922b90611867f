# Libraries the whole tree uses (imported targets are visible from every folder).
find_package(PkgConfig REQUIRED)
find_package(PNG REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
# Debian 12's OpenImageIO CMake package names /usr/include/opencv4, which exists only with
# libopencv-dev; its pkg-config file has no such reference.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET GLOBAL OpenImageIO)

