#include <rbpf/core/Errors.h>
#include <rbpf/core/NumberText.h>
#include <rbpf/eval/TrajectoryIO.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <sstream>

namespace rbpf::eval {

namespace {

// Calls `on_line(fields)` for every non-empty line with comments stripped,
// after checking that it has exactly `columns` finite numbers.
void forEachRecord(const std::string& path, std::size_t columns, const char* layout,
                   const std::function<void(const std::vector<double>&)>& on_line) {
    std::ifstream in(path);
    if (!in) throw IoError::at(path, 0, "cannot open file");
    std::string line;
    std::size_t line_no = 0;
    std::vector<double> fields;
    while (std::getline(in, line)) {
        ++line_no;
        if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
        std::istringstream words(line);
        std::string word;
        fields.clear();
        while (words >> word) {
            const auto v = parseFinite(word);
            if (!v) throw IoError::at(path, line_no, "'" + word + "' is not a finite number");
            fields.push_back(*v);
        }
        if (fields.empty()) continue;
        if (fields.size() != columns)
            throw IoError::at(path, line_no,
                              "expected " + std::to_string(columns) + " numbers (" + layout +
                                  "), found " + std::to_string(fields.size()));
        on_line(fields);
    }
    if (in.bad()) throw IoError::at(path, line_no, "read error");
}

}  // namespace

std::vector<TimedPose> readTrajectory(const std::string& path) {
    std::vector<TimedPose> poses;
    forEachRecord(path, 4, "timestamp x y theta", [&](const std::vector<double>& f) {
        poses.push_back({f[0], {f[1], f[2], f[3]}});
    });
    return poses;
}

std::vector<Relation> readRelations(const std::string& path) {
    std::vector<Relation> relations;
    forEachRecord(path, 8, "t1 t2 x y z roll pitch yaw", [&](const std::vector<double>& f) {
        relations.push_back({f[0], f[1], {f[2], f[3], f[7]}});
    });
    return relations;
}

}  // namespace rbpf::eval
