// SPDX-License-Identifier: Apache-2.0
#include "TimeDirectories.hpp"

#include "core/InputError.hpp"
#include "core/OutputError.hpp"
#include "core/Time.hpp"

#include <vtkIndent.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUtilities.h>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <system_error>

namespace sluice::io {

namespace fs = std::filesystem;

std::string caseName(const fs::path& caseDir) {
    const fs::path absolute = fs::weakly_canonical(fs::absolute(caseDir));
    const std::string name = absolute.filename().string();
    return name.empty() ? std::string("case") : name;
}

fs::path pvdPath(const fs::path& caseDir) {
    return caseDir / (caseName(caseDir) + ".pvd");
}

namespace {

std::string uniqueSuffix() {
    return ".tmp-" + std::to_string(::getpid());
}

/// Puts the complete directory `staging` in the place of the existing `target` and removes the
/// old one. Where the file system can (Linux renameat2 RENAME_EXCHANGE) the two swap in one
/// step, so a kill at any moment leaves a complete directory under the target's name; where it
/// cannot, the old directory is moved aside first and a kill between the two renames leaves
/// the time missing (its hidden .old copy complete).
void replaceDirectory(const fs::path& staging, const fs::path& target, const fs::path& retired) {
    if (::renameat2(AT_FDCWD, staging.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) == 0) {
        fs::remove_all(staging); // the old directory, now under the staging name
        return;
    }
    if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP) {
        throw fs::filesystem_error("cannot exchange directories", staging, target,
                                   std::error_code(errno, std::generic_category()));
    }
    fs::remove_all(retired);
    fs::rename(target, retired);
    fs::rename(staging, target);
    fs::remove_all(retired);
}

/// Writes the .pvd of the time directories present and of `adding` (about to appear) to a
/// staging file beside it, and returns that file: a rename makes it the case's .pvd.
fs::path stagePvd(const fs::path& caseDir, const std::optional<std::string>& adding,
                  const std::string& addingFile = "particles.vtp");

} // namespace

void removeStaleStaging(const fs::path& caseDir) {
    if (!fs::is_directory(caseDir)) {
        return;
    }
    const std::string pvdStaging = pvdPath(caseDir).filename().string() + ".tmp-";
    std::vector<fs::path> stale;
    for (const auto& entry : fs::directory_iterator(caseDir)) {
        const std::string name = entry.path().filename().string();
        const bool timeStaging = name.size() > 1 && name[0] == '.' &&
                                 name.find(".tmp-") != std::string::npos &&
                                 std::isdigit(static_cast<unsigned char>(name[1]));
        if (timeStaging || name.rfind(pvdStaging, 0) == 0) {
            stale.push_back(entry.path());
        }
    }
    for (const auto& path : stale) {
        fs::remove_all(path);
    }
}

namespace {

fs::path stagingDirectoryOrThrow(const fs::path& caseDir, double time, const std::string& tag) {
    const fs::path staging = caseDir / ("." + core::timeName(time) + ".tmp-" + tag);
    fs::remove_all(staging);
    fs::create_directories(staging);
    return staging;
}

fs::path publishOrThrow(const fs::path& caseDir, const fs::path& staging, double time) {
    const std::string name = core::timeName(time);
    const fs::path target = caseDir / name;
    // The .pvd that lists the new directory is written before the directory appears, so that
    // the two renames below follow each other: a kill between them leaves the new directory
    // complete and not yet listed, and the next start of a solver lists it (writePvd).
    fs::path pvd;
    try {
        pvd = stagePvd(caseDir, name, core::particleFile(staging).filename().string());
    } catch (...) {
        fs::remove_all(staging);
        throw;
    }
    if (fs::exists(target)) {
        replaceDirectory(staging, target, caseDir / ("." + name + ".old" + uniqueSuffix()));
    } else {
        fs::rename(staging, target);
    }
    fs::rename(pvd, pvdPath(caseDir));
    return target;
}

template <int Dim>
fs::path writeTimeDirectoryOrThrow(const fs::path& caseDir, double time,
                                   const particles::ParticleSet<Dim>& set, double particleSpacing,
                                   const Extras& extras) {
    const fs::path staging = stagingDirectoryOrThrow(caseDir, time, std::to_string(::getpid()));
    try {
        writeParticleFile<Dim>(staging / "particles.vtp", set, time, particleSpacing, extras);
    } catch (...) {
        fs::remove_all(staging);
        throw;
    }
    return publishOrThrow(caseDir, staging, time);
}

/// f(), its file system errors (ENOSPC, EDQUOT, EROFS, ...) an OutputError about `what`.
template <class F>
auto asOutputError(const fs::path& what, F&& f) {
    try {
        return f();
    } catch (const fs::filesystem_error& e) {
        throw core::OutputError("cannot write the time directory " + what.string() + ": " +
                                e.code().message());
    }
}

} // namespace

template <int Dim>
fs::path writeTimeDirectory(const fs::path& caseDir, double time,
                            const particles::ParticleSet<Dim>& set, double particleSpacing,
                            const Extras& extras) {
    return asOutputError(caseDir / core::timeName(time), [&] {
        return writeTimeDirectoryOrThrow<Dim>(caseDir, time, set, particleSpacing, extras);
    });
}

fs::path stagingDirectory(const fs::path& caseDir, double time, const std::string& tag) {
    return asOutputError(caseDir / core::timeName(time),
                         [&] { return stagingDirectoryOrThrow(caseDir, time, tag); });
}

fs::path publishTimeDirectory(const fs::path& caseDir, const fs::path& staging, double time) {
    return asOutputError(caseDir / core::timeName(time),
                         [&] { return publishOrThrow(caseDir, staging, time); });
}

void writePvd(const fs::path& caseDir) {
    fs::rename(stagePvd(caseDir, std::nullopt), pvdPath(caseDir));
}

namespace {

fs::path stagePvd(const fs::path& caseDir, const std::optional<std::string>& adding,
                  const std::string& addingFile) {
    vtkNew<vtkXMLDataElement> root;
    root->SetName("VTKFile");
    root->SetAttribute("type", "Collection");
    root->SetAttribute("version", "0.1");
    root->SetAttribute("byte_order", "LittleEndian");
    vtkNew<vtkXMLDataElement> collection;
    collection->SetName("Collection");
    std::vector<std::string> surfaces;
    if (fs::is_directory(geometryDir(caseDir))) {
        for (const auto& entry : fs::directory_iterator(geometryDir(caseDir))) {
            if (entry.path().extension() == ".vtp" &&
                entry.path().filename().string().front() != '.') {
                surfaces.push_back(fs::relative(entry.path(), caseDir).generic_string());
            }
        }
        std::sort(surfaces.begin(), surfaces.end());
    }
    std::vector<std::pair<double, std::string>> times;
    for (const auto& t : core::timeDirectories(caseDir)) {
        if (!adding || t.name != *adding) {
            times.emplace_back(t.value, t.name);
        }
    }
    if (adding) {
        times.emplace_back(std::stod(*adding), *adding);
        std::sort(times.begin(), times.end());
    }
    for (const auto& [time, timeName] : times) {
        // The directory being added is still staged: its file is the one it will hold.
        std::vector<std::string> parts{
            adding && timeName == *adding
                ? timeName + "/" + addingFile
                : fs::relative(core::particleFile(caseDir / timeName), caseDir).generic_string()};
        parts.insert(parts.end(), surfaces.begin(), surfaces.end());
        for (std::size_t part = 0; part < parts.size(); ++part) {
            vtkNew<vtkXMLDataElement> dataset;
            dataset->SetName("DataSet");
            dataset->SetAttribute("timestep", timeName.c_str());
            dataset->SetAttribute("group", "");
            dataset->SetAttribute("part", std::to_string(part).c_str());
            dataset->SetAttribute("file", parts[part].c_str());
            collection->AddNestedElement(dataset);
        }
    }
    root->AddNestedElement(collection);

    const fs::path staging = pvdPath(caseDir).string() + uniqueSuffix();
    std::ofstream out(staging);
    out << "<?xml version=\"1.0\"?>\n";
    vtkIndent indent;
    vtkXMLUtilities::FlattenElement(root, out, &indent, 0);
    out << '\n';
    out.close();
    if (!out) {
        fs::remove(staging);
        throw core::OutputError("cannot write " + staging.string() +
                                ": the disk is full or a file size limit was reached");
    }
    return staging;
}

} // namespace

fs::path geometryDir(const fs::path& caseDir) {
    return caseDir / "postProcessing" / "geometry";
}

std::vector<fs::path>
writeGeometry(const fs::path& caseDir,
              const std::vector<std::pair<std::string, vtkSmartPointer<vtkPolyData>>>& surfaces) {
    const fs::path dir = geometryDir(caseDir);
    if (fs::is_directory(dir)) {
        for (const auto& entry : fs::directory_iterator(dir)) {
            if (entry.path().extension() == ".vtp") {
                fs::remove(entry.path());
            }
        }
    }
    std::vector<fs::path> written;
    if (surfaces.empty()) {
        return written;
    }
    fs::create_directories(dir);
    for (const auto& [name, surface] : surfaces) {
        const fs::path target = dir / (name + ".vtp");
        const fs::path staging = dir / ("." + name + uniqueSuffix() + ".vtp");
        vtkNew<vtkXMLPolyDataWriter> writer;
        writer->SetFileName(staging.c_str());
        writer->SetInputData(surface);
        writer->SetDataModeToBinary();
        if (writer->Write() != 1) {
            throw std::runtime_error("cannot write " + staging.string());
        }
        fs::rename(staging, target);
        written.push_back(target);
    }
    return written;
}

std::vector<PvdEntry> readPvd(const fs::path& pvdFile) {
    vtkSmartPointer<vtkXMLDataElement> root;
    root.TakeReference(vtkXMLUtilities::ReadElementFromFile(pvdFile.c_str()));
    if (!root || std::string(root->GetName()) != "VTKFile") {
        throw core::InputError(pvdFile.string(), 0, "", "expected a VTK collection (.pvd) file");
    }
    std::vector<PvdEntry> out;
    vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
    if (!collection) {
        throw core::InputError(pvdFile.string(), 0, "", "expected a <Collection> element");
    }
    for (int i = 0; i < collection->GetNumberOfNestedElements(); ++i) {
        vtkXMLDataElement* e = collection->GetNestedElement(i);
        double t = 0.0;
        const char* file = e->GetAttribute("file");
        if (!e->GetScalarAttribute("timestep", t) || file == nullptr) {
            throw core::InputError(pvdFile.string(), 0, "",
                                   "a <DataSet> lacks its timestep or file attribute");
        }
        int part = 0;
        if (e->GetScalarAttribute("part", part) && part != 0) {
            continue; // a surface particleGen placed
        }
        out.push_back({t, file});
    }
    return out;
}

template fs::path writeTimeDirectory<2>(const fs::path&, double, const particles::ParticleSet<2>&,
                                        double, const Extras&);
template fs::path writeTimeDirectory<3>(const fs::path&, double, const particles::ParticleSet<3>&,
                                        double, const Extras&);

} // namespace sluice::io
