target_sources(rbpf_core PRIVATE
  GridCells.cpp
  TiledGrid.cpp
)
