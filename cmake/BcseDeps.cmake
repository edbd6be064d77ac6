# Light dependencies every part may use. Heavy ones (Embree, Bullet, KDL, assimp)
# are found by the part that needs them, and never reach public headers.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
include(BcsePlugin)
