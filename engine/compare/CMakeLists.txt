# Accuracy comparison: sampling, exact closest points (Embree BVH), distances
# both ways, alignment (coarse + trimmed point-to-plane ICP), colour map.
headscan_engine_stage(compare
  SOURCES
    sampling.cpp
    distance.cpp
    hausdorff.cpp
    alignment.cpp
    colormap.cpp
  DEPS headscan::engine_core
  PRIVATE_DEPS embree TBB::tbb)
