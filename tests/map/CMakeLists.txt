# tests for map
rbpf_add_test(map_tiled_grid_test TiledGrid_test.cpp GridCells_test.cpp)
