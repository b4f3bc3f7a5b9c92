target_sources(rbpf_core PRIVATE
  CarmenLayout.cpp
  CarmenSource.cpp
  GzStream.cpp
  LogFormat.cpp
  LogSummary.cpp
  MrptObjectGuard.cpp
  MrptTime.cpp
  InputGuard.cpp
  OdometryInterpolator.cpp
  OpenSource.cpp
  RawlogSource.cpp
  RawlogWriter.cpp
  ScanNormalization.cpp
)
