#include "study/Study.hpp"

#include "core/Error.hpp"
#include "core/EtcFiles.hpp"
#include "dictionary/Dictionary.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

namespace fs = std::filesystem;

namespace sph {

namespace {

//- A spacing as the shortest text that reads back to it (0.005, not 0.0050000000000000001)
std::string spacingName(Real dx) {
    char text[32];
    for (int digits = 6; digits <= 17; ++digits) {
        std::snprintf(text, sizeof text, "%.*g", digits, dx);
        if (std::strtod(text, nullptr) == dx) break;
    }
    return text;
}

std::string nodeText(const YAML::Node& value) {
    YAML::Emitter out;
    out << YAML::Flow << value;
    return out.c_str();
}

//- The case file a setting names: system/<file>, else constant/<file>
fs::path settingFile(const fs::path& root, const std::string& file) {
    for (const char* folder : {"system", "constant"})
        if (fs::is_regular_file(root / folder / file)) return root / folder / file;
    return {};
}

bool isTimeFolder(const std::string& name) {
    static const std::regex number(R"(^-?[0-9]+(\.[0-9]*)?([eE][-+]?[0-9]+)?$)");
    return std::regex_match(name, number);
}

//- A study folder (of this study or another): it holds run folders marked by sphStudy
bool holdsStudyRuns(const fs::path& dir) {
    if (!fs::is_directory(dir)) return false;
    for (const auto& entry : fs::directory_iterator(dir))
        if (entry.is_directory() && fs::exists(entry.path() / ".sphStudyRun")) return true;
    return false;
}

}  // namespace

std::string describeSettings(const std::vector<StudySetting>& settings) {
    std::string s;
    for (const StudySetting& setting : settings)
        s += (s.empty() ? "" : "; ") + setting.path + ": " + nodeText(setting.value);
    return s.empty() ? "(the case as it stands)" : s;
}

StudyPlan readStudyPlan(const fs::path& caseRoot, const fs::path& studyDict) {
    if (!fs::is_directory(caseRoot / "system")) fail("'" + caseRoot.string() + "' is not a case (no system/ folder)");
    const Dictionary dict = Dictionary::read(studyDict, "studyDict");
    StudyPlan plan;
    plan.caseRoot = caseRoot;
    const std::string folder = dict.word("folder");
    if (folder.empty() || folder.find("..") != std::string::npos || fs::path(folder).is_absolute() ||
        folder == "system" || folder == "constant" || folder == "postProcessing" || isTimeFolder(folder))
        dict.error("folder",
                   "expected a new folder's name inside the case (not system, constant, postProcessing, "
                   "a time or a path leaving the case)");
    plan.folder = caseRoot / folder;
    plan.threads = dict.integer("threads");
    plan.plots = dict.boolean("plots");
    plan.keepStates = dict.boolean("keepStates");
    plan.postProcess = dict.wordList("postProcess");

    std::vector<Real> spacings;
    if (dict.has("spacings")) {
        spacings = dict.scalarList("spacings");
        if (spacings.empty()) dict.error("spacings", "expected at least one spacing (or leave the key out)");
        for (std::size_t k = 0; k < spacings.size(); ++k) {
            if (!(spacings[k] > 0))
                dict.error("spacings", "expected spacings > 0 m, found " + spacingName(spacings[k]));
            for (std::size_t l = 0; l < k; ++l)
                if (spacings[l] == spacings[k]) dict.error("spacings", spacingName(spacings[k]) + " m is given twice");
        }
    }
    const std::vector<Dictionary> variants = dict.list("variants");
    if (variants.empty()) dict.error("variants", "expected at least one variant");
    static const std::regex nameChars(R"(^[A-Za-z0-9._-]+$)");
    std::size_t defaultIndex = 0;
    for (std::size_t v = 0; v < variants.size(); ++v) {
        const std::string name = variants[v].word("name");
        if (!std::regex_match(name, nameChars))
            variants[v].error("name", "expected letters, digits, '.', '_' and '-' only (it names the run folders)");
        for (std::size_t u = 0; u < v; ++u)
            if (variants[u].word("name") == name) variants[v].error("name", "a second variant named '" + name + "'");
        if (name == "default") defaultIndex = v;
    }
    // the settings every run makes, checked as a variant's are
    auto readSettings = [&](const Dictionary& d) {
        std::vector<StudySetting> settings;
        for (const auto& [path, value] : d.settings("set")) {
            const std::string file = path.substr(0, path.find('.'));
            if (settingFile(caseRoot, file).empty())
                d.error("set", "'" + path + "': the case has no system/" + file + " or constant/" + file);
            if (spacings.size() && path == "sphGenerateDict.dx")
                d.error("set", "'" + path + "' is given by spacings: set one or the other");
            settings.push_back({path, value});
        }
        return settings;
    };
    const std::vector<StudySetting> common = readSettings(dict);
    std::vector<std::vector<StudySetting>> variantSettings;
    for (const Dictionary& variant : variants) variantSettings.push_back(readSettings(variant));
    if (dict.has("stability")) {
        const Dictionary s = dict.subDict("stability");
        plan.hasStability = true;
        StudyStability& st = plan.stability;
        st.parameter = s.word("parameter");
        const std::string file = st.parameter.substr(0, st.parameter.find('.'));
        if (st.parameter.find('.') == std::string::npos || st.parameter.back() == '.')
            s.error("parameter", "expected a dictionary file and key path, e.g. controlDict.CFL");
        if (settingFile(caseRoot, file).empty())
            s.error("parameter", "the case has no system/" + file + " or constant/" + file);
        if (spacings.size() && st.parameter == "sphGenerateDict.dx")
            s.error("parameter", "the spacing is given by spacings: map it or list spacings, not both");
        st.values = s.scalarList("values");
        if (st.values.empty()) s.error("values", "expected at least one value");
        for (std::size_t k = 0; k < st.values.size(); ++k)
            for (std::size_t l = 0; l < k; ++l)
                if (st.values[l] == st.values[k]) s.error("values", spacingName(st.values[k]) + " is given twice");
        if (s.has("maxChangePercent")) st.hasMaxChange = true, st.maxChangePercent = s.scalar("maxChangePercent");
        auto clash = [&](const std::vector<StudySetting>& settings, const Dictionary& where) {
            for (const StudySetting& setting : settings)
                if (setting.path == st.parameter)
                    where.error("set", "'" + setting.path + "' is the stability map's parameter: leave it out here");
        };
        clash(common, dict);
        for (std::size_t v = 0; v < variants.size(); ++v) clash(variantSettings[v], variants[v]);
    }
    // the name of the mapped setting in run folders: its last key (dx for the spacing)
    const std::string mapped = plan.stability.parameter.substr(plan.stability.parameter.rfind('.') + 1);
    for (std::size_t v = 0; v < variants.size(); ++v) {
        const Dictionary& variant = variants[v];
        std::vector<StudySetting> settings = common;
        settings.insert(settings.end(), variantSettings[v].begin(), variantSettings[v].end());
        const std::vector<Real> dxs = spacings.empty() ? std::vector<Real>{0} : spacings;
        for (Real dx : dxs) {
            StudyRunSpec run;
            run.variant = variant.word("name");
            run.dx = dx;
            run.isDefault = v == defaultIndex;
            run.name = run.variant + (dx > 0 ? "-dx" + spacingName(dx) : "");
            run.settings = settings;
            if (dx > 0) run.settings.push_back({"sphGenerateDict.dx", YAML::Load(spacingName(dx))});
            if (!plan.hasStability) {
                plan.runs.push_back(run);
                continue;
            }
            run.ladder = run.name;
            run.ladderStart = plan.runs.size();
            for (Real value : plan.stability.values) {
                StudyRunSpec step = run;
                step.stabilityValue = value;
                step.name = run.name + "-" + mapped + spacingName(value);
                step.settings.push_back({plan.stability.parameter, YAML::Load(spacingName(value))});
                if (plan.stability.parameter == "sphGenerateDict.dx") step.dx = value;
                plan.runs.push_back(step);
            }
        }
    }

    const std::vector<Dictionary> scores = dict.has("scores") ? dict.list("scores") : std::vector<Dictionary>{};
    if (scores.empty() && !plan.hasStability)
        dict.error("scores", "expected at least one score (a stability map may have none)");
    for (const Dictionary& s : scores) {
        StudyScore score;
        score.name = s.word("name");
        score.type = s.word("type");
        if (!std::regex_match(score.name, nameChars))
            s.error("name", "expected letters, digits, '.', '_' and '-' only (it names the chart's file)");
        for (const StudyScore& other : plan.scores)
            if (other.name == score.name) s.error("name", "a second score named '" + score.name + "'");
        if (score.type == "slamLoads") {
            score.quantity = s.word("quantity");
            score.reference = s.word("reference");
            plan.slamLoads = true;
            if (!fs::is_regular_file(caseRoot / "system" / "slamLoadsDict"))
                s.error("type", "a slamLoads score needs the case's system/slamLoadsDict");
        } else {
            score.file = s.word("file");
            score.column = s.word("column");
            if (s.has("at")) score.hasAt = true, score.at = s.scalar("at");
        }
        if (s.has("referenceValue")) {
            score.hasReferenceValue = true;
            score.referenceValue = s.scalar("referenceValue");
            if (score.referenceValue == 0)
                s.error("referenceValue", "expected a value other than 0 (errors are relative to it)");
        }
        plan.scores.push_back(score);
    }
    if (plan.stability.hasMaxChange && plan.scores.empty())
        dict.subDict("stability").error("maxChangePercent", "a limit on the scores' changes needs scores");
    for (const Dictionary& p : dict.list("peers")) {
        StudyPeer peer;
        peer.name = p.word("name");
        peer.source = p.word("source");
        if (p.has("dx")) peer.dx = p.scalar("dx");
        peer.wallTime = p.scalar("wallTime");
        for (const Dictionary& s : p.list("scores")) {
            const std::string name = s.word("name");
            bool known = false;
            for (const StudyScore& score : plan.scores) known = known || score.name == name;
            if (!known) s.error("name", "the study has no score named '" + name + "'");
            if (peer.scores.count(name)) s.error("name", "a second value of '" + name + "'");
            peer.scores[name] = s.scalar("value");
        }
        for (const StudyPeer& other : plan.peers)
            if (other.name == peer.name) p.error("name", "a second peer named '" + peer.name + "'");
        plan.peers.push_back(peer);
    }
    return plan;
}

bool isStable(const StudyPlan& plan, const StudyResult& r, const StudyResult& first, std::string* why) {
    if (r.status != "finished") {
        if (why) *why = r.message;
        return false;
    }
    if (!plan.stability.hasMaxChange) return true;
    for (const StudyScore& score : plan.scores) {
        const auto value = r.scores.find(score.name), from = first.scores.find(score.name);
        if (value == r.scores.end() || from == first.scores.end()) continue;
        const Real change = 100 * (value->second / from->second - 1);
        if (!(std::abs(change) <= plan.stability.maxChangePercent)) {
            if (why) {
                char text[200];
                std::snprintf(
                    text, sizeof text, "%s moved %+.3g%% from its value at the first %s (maxChangePercent %g)",
                    score.name.c_str(), change, plan.stability.parameter.c_str(), plan.stability.maxChangePercent);
                *why = text;
            }
            return false;
        }
    }
    return true;
}

void removeRunStates(const fs::path& runCase) {
    for (const auto& entry : fs::directory_iterator(runCase)) {
        const std::string name = entry.path().filename().string();
        if ((entry.is_directory() && isTimeFolder(name)) || entry.path().extension() == ".pvd")
            fs::remove_all(entry.path());
    }
}

void makeRunCase(const fs::path& caseRoot, const fs::path& studyFolder, const fs::path& dest,
                 const std::vector<StudySetting>& settings, const std::string& studyDictName) {
    fs::create_directories(dest);
    const std::string studyTop = studyFolder.lexically_relative(caseRoot).begin()->string();
    for (const auto& entry : fs::directory_iterator(caseRoot)) {
        const std::string name = entry.path().filename().string();
        if (name == studyTop || holdsStudyRuns(entry.path())) continue;
        if (entry.is_directory() && (isTimeFolder(name) || name == "postProcessing" || name.rfind("processor", 0) == 0))
            continue;
        if (entry.path().extension() == ".pvd" || name.rfind("log.", 0) == 0) continue;
        fs::copy(entry.path(), dest / name, fs::copy_options::recursive | fs::copy_options::copy_symlinks);
    }
    // the settings, file by file, in the order given
    std::map<std::string, YAML::Node> files;
    std::vector<std::string> order;
    for (const StudySetting& s : settings) {
        const std::string file = s.path.substr(0, s.path.find('.'));
        if (!files.count(file)) {
            const fs::path path = settingFile(dest, file);
            try {
                files[file] = YAML::LoadFile(path.string());
            } catch (const YAML::Exception& e) { fail(path.string() + ": " + e.msg); }
            if (files[file].IsNull()) files[file] = YAML::Node(YAML::NodeType::Map);
            order.push_back(file);
        }
        YAML::Node node = files[file];
        std::string rest = s.path.substr(file.size() + 1);
        std::vector<std::string> keys;
        for (std::size_t dot; (dot = rest.find('.')) != std::string::npos; rest = rest.substr(dot + 1))
            keys.push_back(rest.substr(0, dot));
        keys.push_back(rest);
        // walk down to the last key's parent, making maps where the keys are absent
        std::vector<YAML::Node> chain{node};
        for (std::size_t k = 0; k + 1 < keys.size(); ++k) {
            YAML::Node next = chain.back()[keys[k]];
            if (next && !next.IsMap())
                fail(studyDictName + ": setting '" + s.path + "': '" + keys[k] + "' in " + file +
                     " is not a dictionary (it holds " + nodeText(next) + ")");
            if (!next) {
                chain.back()[keys[k]] = YAML::Node(YAML::NodeType::Map);
                next = chain.back()[keys[k]];
            }
            chain.push_back(next);
        }
        chain.back()[keys.back()] = YAML::Clone(s.value);
    }
    for (const std::string& file : order) {
        const fs::path path = settingFile(dest, file);
        std::ostringstream text;
        text << "# " << file << " of " << caseRoot.string() << " with the study's settings (sphStudy)\n";
        YAML::Emitter out;
        out << files[file];
        text << out.c_str() << "\n";
        // the changed file must pass its own schema (where one exists: the case's dictionaries)
        if (fs::is_regular_file(etcDir() / "caseDicts" / (file + ".yaml"))) {
            try {
                Dictionary::parse(text.str(), file, path.lexically_relative(dest).string() + " with the settings");
            } catch (const Error& e) {
                std::vector<StudySetting> ofFile;
                for (const StudySetting& s : settings)
                    if (s.path.rfind(file + ".", 0) == 0) ofFile.push_back(s);
                fail(studyDictName + ": the settings " + describeSettings(ofFile) + " make " + file +
                     " invalid: " + e.what());
            }
        }
        std::ofstream f(path);
        f << text.str();
        if (!f) fail("cannot write " + path.string());
    }
}

}  // namespace sph
