target_sources(rbpf_core PRIVATE
  CarmenLayout.cpp
  CarmenSource.cpp
  GzStream.cpp
  LogFormat.cpp
  LogSummary.cpp
  MrptObjectBytes.cpp
  MrptTime.cpp
  InputGuard.cpp
  OdometryInterpolator.cpp
  OpenSource.cpp
  ScanNormalization.cpp
)
