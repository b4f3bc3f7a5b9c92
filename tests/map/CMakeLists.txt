# tests for map
rbpf_add_test(map_tiled_grid_test TiledGrid_test.cpp)
rbpf_add_test(map_tiled_grid_hit_means_test TiledGridHitMeans_test.cpp)
