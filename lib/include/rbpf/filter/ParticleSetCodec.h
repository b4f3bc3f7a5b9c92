#pragma once

// A particle set in a session file (run/SessionFile.h): every map tile and path node the
// particles share is stored once and shared again when read, so the file is about the size of
// the filter's memory (report.json "memory") and a restored set copies as cheaply as the saved
// one. Values round-trip bit for bit.

#include <rbpf/filter/Particle.h>

#include <vector>

namespace rbpf {
class BinaryReader;
class BinaryWriter;
}  // namespace rbpf

namespace rbpf::filter {

void writeParticles(BinaryWriter& out, const std::vector<Particle>& particles);
/// A pose as its three doubles' bits, and back.
void writePose(BinaryWriter& out, const Pose2& p);
Pose2 readPose(BinaryReader& in);
/// A pose the filter computes with: IoError unless finite and within 1000 km of the origin, so
/// every cell it touches has an int index.
Pose2 readFilterPose(BinaryReader& in);
/// What writeParticles wrote. IoError (BinaryReader::fail) for data that cannot be a particle
/// set: a tile or node index out of range, an enum value of no kind, a grid index that does
/// not match its tiles.
std::vector<Particle> readParticles(BinaryReader& in);

}  // namespace rbpf::filter
