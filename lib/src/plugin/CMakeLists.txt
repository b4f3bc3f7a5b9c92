target_sources(rbpf_core PRIVATE
)
