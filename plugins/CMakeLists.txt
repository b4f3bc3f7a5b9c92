# Filter plugins: each folder holds a static algorithm target and a MODULE entry point.
add_subdirectory(annealed_ga)
add_subdirectory(gaussian_resampling)
add_subdirectory(mrpt_rbpf)
