target_sources(rbpf_core PRIVATE
  BasicFilter.cpp
  BuiltinSeams.cpp
  LikelihoodField.cpp
  MotionModel.cpp
  Particle.cpp
  ParticleSetCodec.cpp
  Random.cpp
  RbpfEngine.cpp
  RbpfParams.cpp
  Snapshot.cpp
  Weights.cpp
)
