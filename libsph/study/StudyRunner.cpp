#include "study/Study.hpp"

#include "core/Error.hpp"
#include "core/EtcFiles.hpp"
#include "dictionary/Dictionary.hpp"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <fstream>
#include <regex>
#include <sstream>

namespace fs = std::filesystem;

namespace sph {

namespace {

struct Command {
    int status = 0;  // exit status (128 + signal when killed)
    Real seconds = 0, peakMemoryMB = 0;
};

//- The folder of this program: the suite's other applications are beside it
fs::path binDir() {
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (ec) fail("cannot locate sphStudy's own folder (/proc/self/exe)");
    return exe.parent_path();
}

//- Run a shell command in folder with its output into log; wait4 gives its peak memory
Command run(const std::string& command, const fs::path& folder, const fs::path& log, long threads) {
    // what the child needs is made before the fork (setenv aside, it calls only async-signal-safe functions)
    const std::string path = binDir().string() + ":" + (std::getenv("PATH") ? std::getenv("PATH") : "/usr/bin:/bin");
    const std::string threadCount = std::to_string(threads);
    const auto start = std::chrono::steady_clock::now();
    const pid_t pid = fork();
    if (pid < 0) fail("cannot start '" + command + "' (fork failed)");
    if (pid == 0) {
        if (chdir(folder.c_str()) != 0) _exit(127);
        const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd < 0) _exit(127);
        dup2(fd, 1);
        dup2(fd, 2);
        close(fd);
        setenv("PATH", path.c_str(), 1);
        if (threads > 0) setenv("OMP_NUM_THREADS", threadCount.c_str(), 1);
        execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    int status = 0;
    struct rusage usage {};
    if (wait4(pid, &status, 0, &usage) < 0) fail("lost the process of '" + command + "'");
    Command c;
    c.seconds = std::chrono::duration<Real>(std::chrono::steady_clock::now() - start).count();
    c.peakMemoryMB = static_cast<Real>(usage.ru_maxrss) / 1024;  // (kB)
    c.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return c;
}

std::string readText(const fs::path& file) {
    std::ifstream in(file);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

//- The last non-empty line of a log (an application's error message)
std::string lastLine(const std::string& text) {
    std::istringstream in(text);
    std::string line, last;
    while (std::getline(in, line))
        if (const auto first = line.find_first_not_of(" \t"); first != std::string::npos) last = line.substr(first);
    return last;
}

//- Text as one CSV cell: commas and line breaks turned into ';'
std::string csvCell(std::string text) {
    for (char& c : text)
        if (c == ',' || c == '\n') c = ';';
    return text;
}

std::vector<std::string> splitComma(const std::string& line) {
    std::vector<std::string> fields;
    std::string field;
    std::istringstream in(line);
    while (std::getline(in, field, ',')) fields.push_back(field);
    return fields;
}

//- The score's value (and reference, for slamLoads) in a finished run; fails naming the file
void readScore(const StudyScore& score, const fs::path& runCase, Real& value, Real& reference) {
    if (score.type == "slamLoads") {
        const std::string body = Dictionary::read(runCase / "system" / "slamLoadsDict", "slamLoadsDict").word("body");
        const fs::path file = runCase / "postProcessing" / "sphSlamLoads" / body / "summary.csv";
        std::ifstream in(file);
        if (!in) fail("score '" + score.name + "': no " + file.string());
        std::string line;
        std::vector<std::string> rows;
        while (std::getline(in, line)) {
            const auto f = splitComma(line);
            if (f.size() < 5) continue;
            std::string ref = f[2];
            for (std::size_t k = 3; k + 2 < f.size(); ++k) ref += "," + f[k];
            if (f[0] == score.quantity && ref == score.reference) {
                value = std::stod(f[1]);
                reference = score.hasReferenceValue ? score.referenceValue : std::stod(f[f.size() - 2]);
                return;
            }
            rows.push_back("'" + f[0] + "' against '" + ref + "'");
        }
        std::string known;
        for (std::size_t k = 1; k < rows.size(); ++k) known += (k > 1 ? ", " : "") + rows[k];
        fail("score '" + score.name + "': " + file.string() + " has no quantity '" + score.quantity + "' against '" +
             score.reference + "' (it has " + known + ")");
    }
    const fs::path file = runCase / score.file;
    std::ifstream in(file);
    if (!in) fail("score '" + score.name + "': no " + file.string());
    std::string line;
    std::vector<std::string> header;
    std::vector<std::vector<Real>> rows;
    std::vector<std::vector<std::string>> cells;  // (to refuse a text cell where a number is read)
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        if (header.empty()) {
            header = splitComma(line);
            continue;
        }
        std::vector<Real> row;
        for (const auto& f : splitComma(line)) row.push_back(std::strtod(f.c_str(), nullptr));
        cells.push_back(splitComma(line));
        rows.push_back(row);
    }
    std::size_t column = header.size();
    for (std::size_t k = 0; k < header.size(); ++k)
        if (header[k] == score.column) column = k;
    if (column == header.size())
        fail("score '" + score.name + "': " + file.string() + " has no column '" + score.column + "'");
    if (rows.empty()) fail("score '" + score.name + "': " + file.string() + " has no rows");
    for (std::size_t k = 0; k < cells.size(); ++k)
        for (std::size_t c : {score.hasAt ? std::size_t(0) : column, column}) {
            const std::string& f = c < cells[k].size() ? cells[k][c] : std::string();
            char* end = nullptr;
            std::strtod(f.c_str(), &end);
            if (end == f.c_str())  // (a text cell read as 0 would score silently)
                fail("score '" + score.name + "': " + file.string() + " row " + std::to_string(k + 1) + " has '" + f +
                     "' in column '" + header[c] + "', not a number");
        }
    reference = score.referenceValue;
    if (!score.hasAt) {
        value = rows.back().at(column);
        return;
    }
    for (std::size_t k = 1; k < rows.size(); ++k)
        if ((rows[k - 1][0] - score.at) * (rows[k][0] - score.at) <= 0 && rows[k][0] != rows[k - 1][0]) {
            const Real s = (score.at - rows[k - 1][0]) / (rows[k][0] - rows[k - 1][0]);
            value = (1 - s) * rows[k - 1][column] + s * rows[k][column];
            return;
        }
    fail("score '" + score.name + "': " + file.string() + "'s first column does not reach " + std::to_string(score.at));
}

}  // namespace

StudyResult runStudyCase(const StudyPlan& plan, const fs::path& runCase) {
    StudyResult r;
    // failed: sphSolve stopped (a blow-up, a violated limit); error: another step failed
    auto stopped = [&](const char* status, const std::string& message) {
        r.status = status;
        r.message = message;
        return r;
    };
    auto failed = [&](const std::string& message) { return stopped("failed", message); };
    auto error = [&](const std::string& message) { return stopped("error", message); };
    const fs::path bin = binDir();
    const Command generate =
        run("'" + (bin / "sphGenerate").string() + "'", runCase, runCase / "log.sphGenerate", plan.threads);
    if (generate.status != 0) return error("sphGenerate: " + lastLine(readText(runCase / "log.sphGenerate")));
    const Command solve = run("'" + (bin / "sphSolve").string() + "'", runCase, runCase / "log.sphSolve", plan.threads);
    const std::string log = readText(runCase / "log.sphSolve");
    r.wallTime = solve.seconds;
    r.peakMemoryMB = solve.peakMemoryMB;
    // the solver's progress lines and summary (RunLog): "Time = t ... step n" and
    // "End: n steps, s wall time, p particle-steps/s"
    static const std::regex progress(R"(Time = (\S+)\s+dt = \S+\s+step (\d+)\s+\S+ \S+\s+(\S+) particle-steps/s)");
    static const std::regex end(R"(End: (\d+) steps, (\S+) s wall time, (\S+) particle-steps/s)");
    for (auto it = std::sregex_iterator(log.begin(), log.end(), progress); it != std::sregex_iterator(); ++it) {
        r.endTime = std::stod((*it)[1]);
        r.steps = std::stol((*it)[2]);
        r.particleStepsPerSecond = std::stod((*it)[3]);
    }
    static const std::regex blowUp(R"(blow-up at t = (\S+) s( \(step (\d+)\))?)");
    std::smatch m;
    if (std::regex_search(log, m, blowUp)) {
        r.endTime = std::stod(m[1]);
        if (m[3].matched) r.steps = std::stol(m[3]);
    }
    if (std::regex_search(log, m, end)) {
        r.steps = std::stol(m[1]);
        r.particleStepsPerSecond = std::stod(m[3]);
    }
    if (solve.status != 0) return failed("sphSolve: " + lastLine(log));
    try {
        if (plan.slamLoads) {
            if (run("'" + (bin / "sphSlamLoads").string() + "'", runCase, runCase / "log.sphSlamLoads", plan.threads)
                    .status != 0)
                return error("sphSlamLoads: " + lastLine(readText(runCase / "log.sphSlamLoads")));
        }
        for (std::size_t k = 0; k < plan.postProcess.size(); ++k) {
            const fs::path postLog = runCase / ("log.postProcess" + std::to_string(k + 1));
            if (run(plan.postProcess[k], runCase, postLog, plan.threads).status != 0)
                return error("'" + plan.postProcess[k] + "': " + lastLine(readText(postLog)));
        }
        for (const StudyScore& score : plan.scores) {
            Real value = NAN, reference = NAN;
            readScore(score, runCase, value, reference);
            r.scores[score.name] = value;
            r.references[score.name] = reference;
        }
    } catch (const Error& e) { return error(e.what()); }
    r.status = "finished";
    return r;
}

std::vector<Real> proposeSpacings(const fs::path& caseRoot, std::string& report) {
    const fs::path temp = fs::temp_directory_path() / ("sphStudy-propose-" + std::to_string(getpid()));
    fs::remove_all(temp);
    std::string log;
    try {
        makeRunCase(caseRoot, caseRoot / "study", temp, {}, "");
        const fs::path bin = binDir();
        if (run("'" + (bin / "sphGenerate").string() + "'", temp, temp / "log.sphGenerate", 0).status != 0)
            fail("sphGenerate on a copy of " + caseRoot.string() + ": " + lastLine(readText(temp / "log.sphGenerate")));
        if (run("'" + (bin / "sphSolve").string() + "' -dryRun", temp, temp / "log.sphSolve", 0).status != 0)
            fail("sphSolve -dryRun on a copy of " + caseRoot.string() + ": " +
                 lastLine(readText(temp / "log.sphSolve")));
        log = readText(temp / "log.sphSolve");
    } catch (...) {
        fs::remove_all(temp);
        throw;
    }
    fs::remove_all(temp);
    // the report's Resolution and Convergence lines (SceneReport.cpp); the spacings in brackets
    std::vector<Real> spacings;
    report.clear();
    std::istringstream in(log);
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("  Resolution", 0) == 0) report += line + "\n";
        if (line.rfind("  Convergence", 0) != 0) continue;
        report += line + "\n";
        const auto open = line.find('['), close = line.find(']', open);
        if (open == std::string::npos || close == std::string::npos) fail("sphSolve's Convergence line: " + line);
        for (const std::string& v : splitComma(line.substr(open + 1, close - open - 1)))
            spacings.push_back(std::stod(v));
    }
    if (spacings.empty())
        report = report.empty()
                     ? "sphSolve's report proposes no spacings for this case: the suite's convergence data are those "
                       "of a body entering water (wedgeEntry), and this case has none entering at the start\n"
                     : report +
                           "sphSolve's report proposes no spacings: the body is not yet in the water at the window's "
                           "start (no particles per wetted half-width to scale)\n";
    return spacings;
}

void writeStudyResult(const fs::path& runCase, const StudyRunSpec& run, const StudyResult& r) {
    YAML::Emitter out;
    out << YAML::BeginMap << YAML::Key << "variant" << YAML::Value << run.variant << YAML::Key << "dx" << YAML::Value
        << run.dx << YAML::Key << "settings" << YAML::Value << describeSettings(run.settings) << YAML::Key << "status"
        << YAML::Value << r.status << YAML::Key << "message" << YAML::Value << r.message << YAML::Key << "wallTime"
        << YAML::Value << r.wallTime << YAML::Key << "steps" << YAML::Value << r.steps << YAML::Key << "endTime"
        << YAML::Value << r.endTime << YAML::Key << "particleStepsPerSecond" << YAML::Value << r.particleStepsPerSecond
        << YAML::Key << "peakMemoryMB" << YAML::Value << r.peakMemoryMB << YAML::Key << "scores" << YAML::Value
        << YAML::BeginMap;
    for (const auto& [name, value] : r.scores)
        out << YAML::Key << name << YAML::Value << YAML::Flow << YAML::BeginSeq << value << r.references.at(name)
            << YAML::EndSeq;
    out << YAML::EndMap << YAML::EndMap;
    const fs::path file = runCase / "studyResult.yaml", temporary = runCase / "studyResult.yaml.part";
    {
        std::ofstream f(temporary);
        f << "# sphStudy's record of this run: present, the run is not made again\n" << out.c_str() << "\n";
        if (!f) fail("cannot write " + temporary.string());
    }
    fs::rename(temporary, file);
}

bool readStudyResult(const fs::path& runCase, const StudyRunSpec& run, StudyResult& r) {
    const fs::path file = runCase / "studyResult.yaml";
    if (!fs::exists(file)) return false;
    try {
        const YAML::Node n = YAML::LoadFile(file.string());
        const std::string settings = n["settings"].as<std::string>();
        if (settings != describeSettings(run.settings))
            fail(file.string() + " records a run with other settings (" + settings + ", now " +
                 describeSettings(run.settings) + "): remove " + runCase.string() + " to run it again");
        r.status = n["status"].as<std::string>();
        r.message = n["message"].as<std::string>();
        r.wallTime = n["wallTime"].as<Real>();
        r.steps = n["steps"].as<long>();
        r.endTime = n["endTime"].as<Real>();
        r.particleStepsPerSecond = n["particleStepsPerSecond"].as<Real>();
        r.peakMemoryMB = n["peakMemoryMB"].as<Real>();
        for (const auto& kv : n["scores"]) {
            r.scores[kv.first.as<std::string>()] = kv.second[0].as<Real>();
            r.references[kv.first.as<std::string>()] = kv.second[1].as<Real>();
        }
    } catch (const YAML::Exception& e) {
        fail(file.string() + " is not a readable record (" + e.msg + "): remove " + runCase.string() +
             " to run it again");
    }
    return true;
}

void writeStudyTable(const StudyPlan& plan, const std::vector<StudyResult>& results, const fs::path& file) {
    std::ostringstream out;
    out << "run,variant,dx,default";
    if (plan.hasStability) out << ",ladder,stability_parameter,stability_value,stable";
    out << ",status,wallTime_s,steps,endTime_s,particleSteps_per_s,peakMemory_MB";
    for (const StudyScore& s : plan.scores)
        out << "," << s.name << "," << s.name << "_reference," << s.name << "_error_percent";
    out << ",message\n";
    char number[64];
    auto put = [&](Real v) {
        std::snprintf(number, sizeof number, "%.6g", v);
        out << "," << number;
    };
    for (std::size_t k = 0; k < plan.runs.size(); ++k) {
        const StudyRunSpec& run = plan.runs[k];
        const StudyResult& r = results[k];
        out << run.name << "," << run.variant;
        put(run.dx);
        out << "," << (run.isDefault ? 1 : 0);
        if (plan.hasStability) {
            out << "," << run.ladder << "," << plan.stability.parameter;
            put(run.stabilityValue);
            out << ","
                << (r.status == "skipped" || r.status == "error"  ? ""
                    : isStable(plan, r, results[run.ladderStart]) ? "1"
                                                                  : "0");
        }
        out << "," << r.status;
        put(r.wallTime);
        out << "," << r.steps;
        put(r.endTime);
        put(r.particleStepsPerSecond);
        put(r.peakMemoryMB);
        for (const StudyScore& s : plan.scores) {
            const bool has = r.scores.count(s.name) > 0;
            const Real v = has ? r.scores.at(s.name) : NAN, ref = has ? r.references.at(s.name) : NAN;
            put(v);
            put(ref);
            put(100 * (v / ref - 1));
        }
        out << "," << csvCell(r.message) << "\n";
    }
    // the peers: their scores against the references of the default run (or else the first that has one)
    for (const StudyPeer& peer : plan.peers) {
        out << csvCell(peer.name) << "," << csvCell(peer.name);
        put(peer.dx > 0 ? peer.dx : NAN);
        out << ",0";
        if (plan.hasStability) out << ",,,,";
        out << ",peer";
        put(peer.wallTime);
        out << ",,,,";
        for (const StudyScore& s : plan.scores) {
            Real ref = NAN;
            for (std::size_t k = 0; k < plan.runs.size(); ++k)
                if (results[k].references.count(s.name) && (std::isnan(ref) || plan.runs[k].isDefault))
                    ref = results[k].references.at(s.name);
            const Real v = peer.scores.count(s.name) ? peer.scores.at(s.name) : NAN;
            put(v);
            put(ref);
            put(100 * (v / ref - 1));
        }
        out << "," << csvCell(peer.source) << "\n";
    }
    const fs::path temporary = file.string() + ".part";
    {
        std::ofstream f(temporary);
        f << out.str();
        if (!f) fail("cannot write " + temporary.string());
    }
    fs::rename(temporary, file);
    if (plan.plots) {
        const fs::path script = etcDir() / "postProcessing" / "plotStudy.py";
        const std::string command = "/usr/bin/python3 '" + script.string() + "' '" + file.string() + "'";
        if (std::system(command.c_str()) != 0)
            fail("the charts were not drawn (" + command +
                 " failed; it needs Debian's python3-matplotlib): the table is written; set plots false in "
                 "system/studyDict to skip them");
    }
}

}  // namespace sph
