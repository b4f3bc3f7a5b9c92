target_sources(rbpf_core PRIVATE
  TiledGrid.cpp
)
