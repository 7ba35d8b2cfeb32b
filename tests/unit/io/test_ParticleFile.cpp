// SPDX-License-Identifier: Apache-2.0
#include "core/InputError.hpp"
#include "core/Time.hpp"
#include "io/ParticleFile.hpp"
#include "io/TimeDirectories.hpp"

#include <gtest/gtest.h>
#include <vtkBase64Utilities.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkTypeInt64Array.h>
#include <vtkXMLPPolyDataReader.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include <unistd.h>

using namespace sluice;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
    const fs::path dir =
        fs::temp_directory_path() / ("sluice_test_io_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

template <int Dim>
particles::ParticleSet<Dim> randomSet(std::size_t n) {
    std::mt19937_64 rng(42);
    std::normal_distribution<double> u(0.0, 1.0);
    particles::ParticleSet<Dim> set;
    for (std::size_t i = 0; i < n; ++i) {
        typename particles::ParticleSet<Dim>::Vec x;
        typename particles::ParticleSet<Dim>::Vec v;
        for (int k = 0; k < Dim; ++k) {
            x[k] = u(rng);
            v[k] = u(rng) * 1e-7; // values that a text format would round
        }
        set.add(x, v, 1000.0 + u(rng), u(rng) * 1e4, 0.001 * (1.0 + std::abs(u(rng))),
                static_cast<particles::Kind>(i % 3),
                static_cast<std::int64_t>(i * 7 + (1LL << 40)));
    }
    return set;
}

template <class T>
bool bitEqual(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

template <int Dim>
void roundTrip() {
    const auto dir = scratch("roundtrip" + std::to_string(Dim));
    const auto set = randomSet<Dim>(1000);
    io::writeParticleFile<Dim>(dir / "particles.vtp", set, 0.125, 0.01);
    const auto back = io::readParticleFile<Dim>(dir / "particles.vtp");
    EXPECT_TRUE(bitEqual(set.position, back.particles.position));
    EXPECT_TRUE(bitEqual(set.velocity, back.particles.velocity));
    EXPECT_TRUE(bitEqual(set.density, back.particles.density));
    EXPECT_TRUE(bitEqual(set.pressure, back.particles.pressure));
    EXPECT_TRUE(bitEqual(set.mass, back.particles.mass));
    EXPECT_TRUE(bitEqual(set.kind, back.particles.kind));
    EXPECT_TRUE(bitEqual(set.id, back.particles.id));
    EXPECT_EQ(back.time, 0.125);
    ASSERT_TRUE(back.particleSpacing);
    EXPECT_EQ(*back.particleSpacing, 0.01);
    // Binary appended and compressed, as the case format says.
    std::ifstream in(dir / "particles.vtp", std::ios::binary);
    const std::string head((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(head.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
    EXPECT_NE(head.find("format=\"appended\""), std::string::npos);
    EXPECT_NE(head.find("<AppendedData encoding=\"raw\">"), std::string::npos);
    fs::remove_all(dir);
}

/// Writes a .vtp by hand with VTK, leaving out or changing one array.
void writeBroken(const fs::path& file, const std::string& omit, const std::string& threeComponent,
                 double kindValue = 0.0, bool duplicateIds = false, double z = 0.0) {
    vtkNew<vtkPoints> points;
    points->InsertNextPoint(0.0, 0.0, z);
    points->InsertNextPoint(1.0, 0.0, 0.0);
    vtkNew<vtkPolyData> poly;
    poly->SetPoints(points);
    const auto add = [&](const char* name, int comps, double value) {
        if (omit == name) {
            return;
        }
        vtkNew<vtkDoubleArray> a;
        a->SetName(name);
        a->SetNumberOfComponents(threeComponent == name ? 3 : comps);
        a->SetNumberOfTuples(2);
        a->Fill(value);
        poly->GetPointData()->AddArray(a);
    };
    add("velocity", 3, 0.0);
    add("density", 1, 1000.0);
    add("pressure", 1, 0.0);
    add("mass", 1, 1.0);
    if (omit != "kind") {
        vtkNew<vtkIntArray> k;
        k->SetName("kind");
        k->SetNumberOfTuples(2);
        k->SetValue(0, static_cast<int>(kindValue));
        k->SetValue(1, 0);
        poly->GetPointData()->AddArray(k);
    }
    if (omit != "id") {
        vtkNew<vtkTypeInt64Array> id;
        id->SetName("id");
        id->SetNumberOfTuples(2);
        id->SetValue(0, 5);
        id->SetValue(1, duplicateIds ? 5 : 6);
        poly->GetPointData()->AddArray(id);
    }
    vtkNew<vtkXMLPolyDataWriter> w;
    w->SetFileName(file.c_str());
    w->SetInputData(poly);
    ASSERT_EQ(w->Write(), 1);
}

/// A file of tests/unit/io/data/ (damaged particle files, each a fuzzParticleFile finding).
fs::path dataFile(const std::string& name) {
    return fs::path(SLUICE_SOURCE_DIR) / "tests/unit/io/data" / name;
}

std::string readError(const fs::path& file) {
    try {
        io::readParticleFile<2>(file);
    } catch (const core::InputError& e) {
        EXPECT_EQ(e.file(), file.string());
        return e.what();
    }
    ADD_FAILURE() << "no error for " << file;
    return "";
}

/// Reading `name` of tests/unit/io/data is an input error naming the file whose message holds
/// `expected`.
void expectRefused(const std::string& name, const std::string& expected) {
    const std::string message = readError(dataFile(name));
    EXPECT_NE(message.find(expected), std::string::npos) << name << ": " << message;
}

} // namespace

TEST(ParticleFile, RoundTripIsBitExact2D) {
    roundTrip<2>();
}
TEST(ParticleFile, RoundTripIsBitExact3D) {
    roundTrip<3>();
}

TEST(ParticleFile, ExtraArraysAreWritten) {
    const auto dir = scratch("extra");
    const auto set = randomSet<2>(10);
    io::Extras extras;
    extras.arrays.push_back({"acceleration", 3, std::vector<double>(30)});
    for (std::size_t i = 0; i < 30; ++i) {
        extras.arrays[0].values[i] = 1.0 / (1.0 + static_cast<double>(i));
    }
    extras.fieldValues["soundSpeed"] = 1.0 / 3.0;
    io::writeParticleFile<2>(dir / "p.vtp", set, 0.0, 0.01, extras);
    const auto back = io::readParticleFile<2>(dir / "p.vtp");
    ASSERT_EQ(back.extras.arrays.size(), 1u);
    EXPECT_EQ(back.extras.arrays[0].name, "acceleration");
    EXPECT_EQ(back.extras.arrays[0].components, 3);
    EXPECT_TRUE(bitEqual(back.extras.arrays[0].values, extras.arrays[0].values));
    EXPECT_EQ(back.extras.fieldValues.at("soundSpeed"), 1.0 / 3.0);
    ASSERT_NE(back.extras.array("acceleration"), nullptr);
    EXPECT_EQ(back.extras.array("velocity"), nullptr);
    fs::remove_all(dir);
}

// For ParaView (issue 18, item 4): the point array `region` (the index of the region holding
// each id, -1 for none) and `regionNames`, the kernel's name and smoothing length as field
// data. `region` is derived from the ids, so reading it back adds no extra array.
TEST(ParticleFile, RegionsAndTheKernelAreThereForParaView) {
    const auto dir = scratch("regions");
    auto set = randomSet<2>(10);
    for (std::size_t i = 0; i < set.size(); ++i) {
        set.id[i] = static_cast<std::int64_t>(i);
    }
    io::Extras extras;
    extras.regions = {{"water", 0, 6}, {"tank", 6, 3}}; // id 9 in none
    extras.fieldStrings["kernel"] = "wendlandC2";
    extras.fieldValues["smoothingLength"] = 0.013;
    io::writeParticleFile<2>(dir / "p.vtp", set, 0.0, 0.01, extras);

    vtkNew<vtkXMLPolyDataReader> r;
    r->SetFileName((dir / "p.vtp").c_str());
    r->Update();
    auto* region = vtkIntArray::SafeDownCast(r->GetOutput()->GetPointData()->GetArray("region"));
    ASSERT_NE(region, nullptr);
    for (vtkIdType i = 0; i < 10; ++i) {
        EXPECT_EQ(region->GetValue(i), i < 6 ? 0 : (i < 9 ? 1 : -1)) << i;
    }
    auto* names = vtkStringArray::SafeDownCast(
        r->GetOutput()->GetFieldData()->GetAbstractArray("regionNames"));
    ASSERT_NE(names, nullptr);
    ASSERT_EQ(names->GetNumberOfValues(), 2);
    EXPECT_EQ(names->GetValue(0), "water");
    EXPECT_EQ(names->GetValue(1), "tank");
    auto* kernel =
        vtkStringArray::SafeDownCast(r->GetOutput()->GetFieldData()->GetAbstractArray("kernel"));
    ASSERT_NE(kernel, nullptr);
    EXPECT_EQ(kernel->GetValue(0), "wendlandC2");

    const auto back = io::readParticleFile<2>(dir / "p.vtp");
    EXPECT_EQ(back.extras.array("region"), nullptr);
    EXPECT_TRUE(back.extras.arrays.empty());
    ASSERT_EQ(back.extras.regions.size(), 2u);
    EXPECT_EQ(back.extras.regions[1].name, "tank");
    EXPECT_EQ(back.extras.fieldValues.at("smoothingLength"), 0.013);
    fs::remove_all(dir);
}

TEST(ParticleFile, BadFilesGiveClearErrors) {
    const auto dir = scratch("broken");
    writeBroken(dir / "good.vtp", "", "");
    EXPECT_NO_THROW(io::readParticleFile<2>(dir / "good.vtp"));

    writeBroken(dir / "noMass.vtp", "mass", "");
    EXPECT_NE(readError(dir / "noMass.vtp").find("'mass' is missing"), std::string::npos);
    writeBroken(dir / "noId.vtp", "id", "");
    EXPECT_NE(readError(dir / "noId.vtp").find("'id' is missing"), std::string::npos);
    writeBroken(dir / "vectorDensity.vtp", "", "density");
    EXPECT_NE(readError(dir / "vectorDensity.vtp")
                  .find("array 'density': expected 1 component(s), found 3"),
              std::string::npos);
    writeBroken(dir / "badKind.vtp", "", "", 7.0);
    EXPECT_NE(readError(dir / "badKind.vtp").find("kind"), std::string::npos);
    writeBroken(dir / "dupIds.vtp", "", "", 0.0, true);
    EXPECT_NE(readError(dir / "dupIds.vtp").find("unique"), std::string::npos);
    writeBroken(dir / "z.vtp", "", "", 0.0, false, 0.5);
    EXPECT_NE(readError(dir / "z.vtp").find("z = 0"), std::string::npos);
    EXPECT_NO_THROW(io::readParticleFile<3>(dir / "z.vtp"));

    std::ofstream(dir / "text.vtp") << "dimensions: 2\nthis is not VTK\n";
    EXPECT_NE(readError(dir / "text.vtp").find("expected a VTK XML PolyData file"),
              std::string::npos);
    std::ofstream(dir / "truncated.vtp")
        << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\"><PolyData><Piece";
    EXPECT_NE(readError(dir / "truncated.vtp").find("VTK cannot read it"), std::string::npos);
    EXPECT_NE(readError(dir / "absent.vtp").find("does not exist"), std::string::npos);
    fs::remove_all(dir);
}

TEST(TimeDirectories, AppearWholeAndThePvdListsThemInOrder) {
    const auto caseDir = scratch("case") / "myCase";
    fs::create_directories(caseDir);
    const auto set = randomSet<2>(50);
    for (const double t : {0.0, 0.1, 0.05, 1.25}) {
        io::writeTimeDirectory<2>(caseDir, t, set, 0.01);
    }
    // Rewriting an existing time replaces it.
    io::writeTimeDirectory<2>(caseDir, 0.05, set, 0.01);
    const auto entries = io::readPvd(caseDir / "myCase.pvd");
    ASSERT_EQ(entries.size(), 4u);
    EXPECT_EQ(entries[0].file, "0/particles.vtp");
    EXPECT_EQ(entries[1].file, "0.05/particles.vtp");
    EXPECT_DOUBLE_EQ(entries[2].time, 0.1);
    EXPECT_EQ(entries[3].file, "1.25/particles.vtp");
    for (const auto& e : entries) {
        EXPECT_TRUE(fs::exists(caseDir / e.file));
    }
    // Nothing temporary is left behind.
    for (const auto& entry : fs::directory_iterator(caseDir)) {
        EXPECT_NE(entry.path().filename().string().front(), '.') << entry.path();
    }
    EXPECT_EQ(io::caseName(caseDir), "myCase");
    fs::remove_all(caseDir.parent_path());
}

TEST(TimeDirectories, AFailedWriteLeavesNoTimeDirectory) {
    const auto caseDir = scratch("failed");
    particles::ParticleSet<2> set = randomSet<2>(5);
    // Make the write fail: the staging directory cannot be created inside a read-only case.
    fs::permissions(caseDir, fs::perms::owner_read | fs::perms::owner_exec);
    if (::geteuid() == 0) {
        // root ignores permissions; use a case directory that is a file instead.
        fs::permissions(caseDir, fs::perms::owner_all);
        fs::remove_all(caseDir);
        std::ofstream(caseDir) << "not a directory";
    }
    EXPECT_ANY_THROW(io::writeTimeDirectory<2>(caseDir, 0.5, set, 0.01));
    EXPECT_FALSE(fs::exists(caseDir / "0.5"));
    fs::permissions(caseDir, fs::perms::owner_all);
    fs::remove_all(caseDir);
}

TEST(TimeDirectories, ARewriteReplacesTheDirectoryWholeAndLeavesNothingBehind) {
    const auto caseDir = scratch("rewrite");
    particles::ParticleSet<2> set = randomSet<2>(5);
    io::writeTimeDirectory<2>(caseDir, 0.5, set, 0.01);
    set.position[0].x() = 42.0;
    io::writeTimeDirectory<2>(caseDir, 0.5, set, 0.01); // the same time again
    EXPECT_EQ(io::readParticleFile<2>(caseDir / "0.5" / "particles.vtp").particles.position[0].x(),
              42.0);
    for (const auto& entry : fs::directory_iterator(caseDir)) {
        EXPECT_NE(entry.path().filename().string()[0], '.') << entry.path();
    }
    const auto pvd = io::readPvd(io::pvdPath(caseDir));
    ASSERT_EQ(pvd.size(), 1u);
    fs::remove_all(caseDir);
}

TEST(TimeDirectories, WhatAKilledWriterLeftIsRemovedAndTheDirectoriesKept) {
    const auto caseDir = scratch("killed");
    const particles::ParticleSet<2> set = randomSet<2>(5);
    io::writeTimeDirectory<2>(caseDir, 0.5, set, 0.01);
    fs::create_directories(caseDir / ".0.6.tmp-123");     // a staging copy
    fs::create_directories(caseDir / ".0.5.old.tmp-123"); // a retired one
    std::ofstream(caseDir / (io::caseName(caseDir) + ".pvd.tmp-123")) << "<?xml";
    fs::create_directories(caseDir / ".git"); // not ours
    io::removeStaleStaging(caseDir);
    EXPECT_FALSE(fs::exists(caseDir / ".0.6.tmp-123"));
    EXPECT_FALSE(fs::exists(caseDir / ".0.5.old.tmp-123"));
    EXPECT_FALSE(fs::exists(caseDir / (io::caseName(caseDir) + ".pvd.tmp-123")));
    EXPECT_TRUE(fs::exists(caseDir / ".git"));
    EXPECT_TRUE(fs::exists(caseDir / "0.5" / "particles.vtp"));
    EXPECT_TRUE(fs::exists(io::pvdPath(caseDir)));
    fs::remove_all(caseDir);
}

// A fuzzParticleFile finding (fuzz/README.md): a particles.vtp whose appended data's block
// header claims a last block of about 10^18 bytes. VTK allocated for the claim; the
// std::bad_alloc it threw went up to the application as "Error: std::bad_alloc", naming no file
// (and under AddressSanitizer it was a crash). The block headers are now checked before VTK
// reads the data, and the file is an input error that names it and the array.
TEST(ParticleFile, ADamagedBlockHeaderIsAnInputErrorNamingTheFile) {
    const std::filesystem::path file =
        std::filesystem::path(SLUICE_SOURCE_DIR) / "tests/unit/io/data/damagedBlockHeader.vtp";
    for (const int dim : {2, 3}) {
        try {
            if (dim == 2) {
                io::readParticleFile<2>(file);
            } else {
                io::readParticleFile<3>(file);
            }
            ADD_FAILURE() << "the damaged file was read";
        } catch (const core::InputError& e) {
            EXPECT_NE(std::string(e.what()).find("damagedBlockHeader.vtp: VTK cannot read it as "
                                                 "XML PolyData: the data of array 'region:tank' "
                                                 "has a damaged block header"),
                      std::string::npos)
                << e.what();
        }
    }
}

// A fuzzParticleFile finding: a compressed array whose block header gives block size 0. VTK
// 9.1 divides by it (vtkXMLDataParser::ReadCompressedData) and the process died of SIGFPE in
// every build. The block headers are checked first.
TEST(ParticleFile, AZeroBlockSizeIsAnInputErrorNotASignal) {
    expectRefused("zeroBlockSize.vtp", "the data of array 'offsets' has a damaged block "
                                       "header (0 blocks, block size 0, last block 32768)");
}

// A fuzzParticleFile finding (600 s run, 208 executions): a compressed array whose header
// claims a compressed block of about 8e18 bytes. VTK allocates a block's compressed size before
// it reads it; a release build turned the std::bad_alloc into an input error, but under
// AddressSanitizer the allocation aborts the process. The header's claims are checked against
// the file (compressed sizes) and the machine (uncompressed) first.
TEST(ParticleFile, ABlockSizeBeyondTheFileIsADamagedHeader) {
    const std::string message = readError(dataFile("hugeBlockSize.vtp"));
    EXPECT_NE(message.find("hugeBlockSize.vtp: VTK cannot read it as XML PolyData: the data of "
                           "array '"),
              std::string::npos)
        << message;
    EXPECT_NE(message.find("has a damaged block header: its compressed blocks claim"),
              std::string::npos)
        << message;
}

// The uncompressed side of the same: particleGen's file with the velocity's block size set to
// 2^60 bytes (one block, its compressed size unchanged). VTK would allocate 2^60 bytes to
// inflate it.
TEST(ParticleFile, AnUncompressedBlockBeyondTheMachineIsADamagedHeader) {
    const std::string message = readError(dataFile("hugeUncompressedBlock.vtp"));
    EXPECT_NE(message.find("the data of array 'velocity' has a damaged block header: it needs "
                           "about"),
              std::string::npos)
        << message;
    EXPECT_NE(message.find("and this machine has"), std::string::npos) << message;
}

// A fuzzParticleFile finding (a second 600 s run, 11092 executions): the offset of array
// 'region:tank' one byte off (211 for 210), so its header reads as no blocks of about 1e18
// bytes (and a last block of 1.3e18). VTK allocated the block size although there are no
// blocks (under ASan, an abort). Since a header of no blocks must have an empty last block, this
// one is refused for that; noBlocksOfHugeSize.vtp keeps the allocation's case: no blocks of
// 2^60 bytes and an empty last block.
TEST(ParticleFile, AShiftedOffsetIsADamagedHeaderNotAnAllocation) {
    expectRefused("shiftedOffset.vtp",
                  "the data of array 'region:tank' has a damaged block header (0 blocks, "
                  "block size 1152921504606847104, last block 1297036692682702848)");
}

TEST(ParticleFile, NoBlocksOfAHugeSizeAreADamagedHeaderNotAnAllocation) {
    expectRefused("noBlocksOfHugeSize.vtp",
                  "the data of array 'region:tank' has a damaged block header: it "
                  "needs about");
}

// A fuzzParticleFile finding (a third 600 s run, 59399 executions): a string array with an
// offset and no format attribute, which VTK reads as appended data; its header claimed about
// 3e13 blocks and VTK sized a vector for them (under ASan, an abort). It is checked as
// appended.
TEST(ParticleFile, AnArrayWithoutAFormatIsCheckedAsAppended) {
    expectRefused("arrayWithoutFormat.vtp", "the data of array 'Slappended' ");
}

// A fuzzParticleFile finding (a 600 s run, after 1165 executions): an array of format
// 'appen$ed', among other changes. The header checks look at appended arrays only, and VTK then
// sized a vector for a compression header's claim of 1.3e17 blocks (under ASan, an abort; in a
// release build a std::bad_alloc, which became a vaguer error). A format VTK does not know is
// refused first.
TEST(ParticleFile, AFormatVtkDoesNotKnowIsAnInputError) {
    expectRefused("unknownFormat.vtp",
                  "has format 'appen$ed', which is none of VTK's (ascii, binary, "
                  "appended)");
}

// A fuzzParticleFile finding (a 30 s run of fuzz/run -seed 1): an element 'DataAry' with no
// type attribute inside FieldData. VTK reads every element there as an array and dereferenced the
// null it made for this one (SIGSEGV in vtkXMLReader::ReadXMLInformation). Only DataArray and
// Array elements may stand inside FieldData, PointData, Points and the cell arrays.
TEST(ParticleFile, AnElementThatIsNoArrayAmongTheArraysIsAnInputErrorNotASignal) {
    expectRefused("misnamedArrayElement.vtp",
                  "element 'DataAry' inside FieldData is no array (DataArray or Array)");
}

// A fuzzParticleFile finding: a field array of type "Int32g". VTK 9.1 makes no array for a type
// it does not know and then dereferences it (vtkXMLReader::ReadXMLInformation): SIGSEGV in
// every build. Every array's type name is checked first.
TEST(ParticleFile, AnUnknownArrayTypeIsAnInputErrorNotASignal) {
    expectRefused("unknownArrayType.vtp", "array 'SluiceVersion' has type 'Int32g', which is "
                                          "no VTK type");
}

// A fuzzParticleFile finding (fuzz/run -seed 1 30 on a fresh clone, 663 executions): the header
// of array 'region:tank' says no blocks and a last block of 16 bytes. VTK 9.1 takes the data's
// size as blocks x blockSize - blockSize + lastSize, which wraps round to about 2^64 for no
// blocks, and read block 0 of none (SIGSEGV in vtkXMLDataParser::ReadBlock). A header of no
// blocks must also have an empty last block.
TEST(ParticleFile, NoBlocksButALastBlockIsADamagedHeaderNotASignal) {
    expectRefused("noBlocksButALastBlock.vtp",
                  "the data of array 'region:tank' has a damaged block header (0 "
                  "blocks, block size 32768, last block 16)");
}

// A fuzzParticleFile finding (a 600 s run, 10020 executions): string array 'regionNames' with
// NumberOfTuples 1 over data that holds two strings. VTK 9.1 stores every string of the data it
// reads, past the array's end (SIGSEGV in vtkXMLReader::ReadArrayValues). A string array's data
// may hold no more strings than its values.
TEST(ParticleFile, MoreStringsThanValuesIsAnInputErrorNotASignal) {
    expectRefused("moreStringsThanValues.vtp",
                  "the data of array 'regionNames' holds 2 strings, more than its 1 "
                  "values");
}

// Every layout VTK's writer makes (ascii, inline binary, appended raw or base64; zlib, LZ4 or no
// compression; 32- or 64-bit headers), as ParaView's "Save Data" does, reads back the particles of
// Sluice's own file bit for bit: the checks of the readers' inputs (the block headers, the strings
// of a string array) pass every one of them, and the string check fires in each.
TEST(ParticleFile, EveryLayoutOfVtksWriterReadsBack) {
    const auto dir = scratch("layouts");
    const auto set = randomSet<3>(300);
    io::writeParticleFile<3>(dir / "particles.vtp", set, 0.125, 0.01);
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName((dir / "particles.vtp").c_str());
    reader->Update();
    int layouts = 0;
    for (const int mode : {vtkXMLWriter::Ascii, vtkXMLWriter::Binary, vtkXMLWriter::Appended}) {
        for (const bool base64 : {false, true}) {
            for (const int compressor :
                 {vtkXMLWriter::NONE, vtkXMLWriter::ZLIB, vtkXMLWriter::LZ4}) {
                for (const int header : {vtkXMLWriter::UInt32, vtkXMLWriter::UInt64}) {
                    const std::string name =
                        "m" + std::to_string(mode) + "b" + std::to_string(base64) + "c" +
                        std::to_string(compressor) + "h" + std::to_string(header) + ".vtp";
                    vtkNew<vtkXMLPolyDataWriter> writer;
                    writer->SetInputData(reader->GetOutput());
                    writer->SetFileName((dir / name).c_str());
                    writer->SetDataMode(mode);
                    writer->SetEncodeAppendedData(base64);
                    writer->SetCompressorType(compressor);
                    writer->SetHeaderType(header);
                    ASSERT_EQ(writer->Write(), 1) << name;
                    const auto back = io::readParticleFile<3>(dir / name);
                    EXPECT_TRUE(bitEqual(set.position, back.particles.position)) << name;
                    EXPECT_TRUE(bitEqual(set.velocity, back.particles.velocity)) << name;
                    EXPECT_TRUE(bitEqual(set.id, back.particles.id)) << name;
                    EXPECT_EQ(back.time, 0.125) << name;
                    ++layouts;
                    // The same file with its version string counted as no value: VTK would
                    // store the string past the array's end.
                    std::ifstream in(dir / name, std::ios::binary);
                    std::string text((std::istreambuf_iterator<char>(in)),
                                     std::istreambuf_iterator<char>());
                    const std::string one = "Name=\"SluiceVersion\" NumberOfTuples=\"1\"";
                    const auto at = text.find(one);
                    ASSERT_NE(at, std::string::npos) << name;
                    text.replace(at, one.size(), "Name=\"SluiceVersion\" NumberOfTuples=\"0\"");
                    std::ofstream(dir / ("none" + name), std::ios::binary) << text;
                    const std::string message = readError(dir / ("none" + name));
                    EXPECT_NE(message.find("the data of array 'SluiceVersion' holds 1 strings, "
                                           "more than its 0 values"),
                              std::string::npos)
                        << name << ": " << message;
                }
            }
        }
    }
    EXPECT_EQ(layouts, 36);
    fs::remove_all(dir);
}

// A fuzzParticleFile finding (a 600 s run, 169 728 executions): array 'SluiceVersion' with offset
// ';1'. VTK reads an array with an offset as appended data and, the offset being no number, from
// offset 0, another array's data, whose bytes made more strings than the array's one value
// (SIGSEGV in vtkXMLReader::ReadArrayValues). An offset that is no number is an input error.
TEST(ParticleFile, AnOffsetThatIsNoNumberIsAnInputErrorNotASignal) {
    expectRefused("offsetNoNumber.vtp",
                  "array 'SluiceVersion' has offset ';1', which is no number");
}

// The header checks look at inline binary data too: VTK's reader divides by an inline array's
// block size as by an appended one's. The file of VTK's writer in its binary layout (zlib,
// 64-bit headers) with the block size of array 'density' set to 0 is refused, naming the array.
TEST(ParticleFile, AnInlineBlockSizeOfZeroIsAnInputErrorNotASignal) {
    const auto dir = scratch("inlineHeader");
    io::writeParticleFile<2>(dir / "particles.vtp", randomSet<2>(50), 0.0, 0.01);
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName((dir / "particles.vtp").c_str());
    reader->Update();
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputData(reader->GetOutput());
    writer->SetFileName((dir / "binary.vtp").c_str());
    writer->SetDataMode(vtkXMLWriter::Binary);
    writer->SetCompressorType(vtkXMLWriter::ZLIB);
    writer->SetHeaderType(vtkXMLWriter::UInt64);
    ASSERT_EQ(writer->Write(), 1);
    std::ifstream in(dir / "binary.vtp", std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    // The header's first three words (blocks, block size, last block) are its first 32
    // base64 characters after the start tag.
    const auto tag = text.find("Name=\"density\"");
    ASSERT_NE(tag, std::string::npos);
    auto at = text.find('>', tag) + 1;
    while (std::isspace(static_cast<unsigned char>(text[at]))) {
        ++at;
    }
    unsigned char words[24];
    ASSERT_EQ(vtkBase64Utilities::DecodeSafely(
                  reinterpret_cast<const unsigned char*>(text.data() + at), 32, words, 24),
              24u);
    std::memset(words + 8, 0, 8); // block size 0
    unsigned char encoded[33];
    ASSERT_EQ(vtkBase64Utilities::Encode(words, 24, encoded, 0), 32u);
    text.replace(at, 32, reinterpret_cast<const char*>(encoded), 32);
    std::ofstream(dir / "zeroBlockSize.vtp", std::ios::binary) << text;
    const std::string message = readError(dir / "zeroBlockSize.vtp");
    EXPECT_NE(message.find("the data of array 'density' has a damaged block header (1 blocks, "
                           "block size 0"),
              std::string::npos)
        << message;
    fs::remove_all(dir);
}

// A parallel run's time directory (issue 16): each rank's particles a piece, particles.pvtp the
// summary. Read back as one file they are the pieces one after the other, bit for bit, extras
// too; VTK's own parallel reader (what ParaView opens) sees every particle; a piece whose ids
// repeat another's is refused.
TEST(ParticleFile, PiecesOfAParallelRunReadAsOneFile) {
    const auto dir = scratch("pieces");
    const auto set = randomSet<3>(700);
    const std::size_t cuts[] = {0, 250, 250, 700}; // piece 1 is empty
    io::Extras all;
    all.arrays.push_back({"densityRate", 1, std::vector<double>(set.size())});
    for (std::size_t i = 0; i < set.size(); ++i) {
        all.arrays[0].values[i] = std::sqrt(static_cast<double>(i) + 0.5);
    }
    all.fieldValues["soundSpeed"] = 14.5;
    const fs::path summary = dir / "particles.pvtp";
    for (int piece = 0; piece < 3; ++piece) {
        std::vector<std::size_t> mine;
        for (std::size_t i = cuts[piece]; i < cuts[piece + 1]; ++i) {
            mine.push_back(i);
        }
        auto part = set;
        part.keep(mine);
        part.add(set.position[0], set.velocity[0], 1000.0, 0.0, 1.0, particles::Kind::fluid,
                 -1); // a ghost: after the piece's own particles, not written
        io::Extras extras = all;
        extras.arrays[0].values.assign(all.arrays[0].values.begin() + cuts[piece],
                                       all.arrays[0].values.begin() + cuts[piece + 1]);
        io::writeParticlePiece<3>(summary, part, mine.size(), 0.25, 0.01, extras, piece, 3);
    }
    EXPECT_TRUE(fs::exists(dir / "particles_2.vtp"));
    EXPECT_EQ(core::particleFile(dir), summary);

    const auto back = io::readParticleFile<3>(summary);
    EXPECT_TRUE(bitEqual(set.position, back.particles.position));
    EXPECT_TRUE(bitEqual(set.velocity, back.particles.velocity));
    EXPECT_TRUE(bitEqual(set.density, back.particles.density));
    EXPECT_TRUE(bitEqual(set.id, back.particles.id));
    EXPECT_TRUE(bitEqual(set.kind, back.particles.kind));
    ASSERT_NE(back.extras.array("densityRate"), nullptr);
    EXPECT_TRUE(bitEqual(back.extras.array("densityRate")->values, all.arrays[0].values));
    EXPECT_EQ(back.time, 0.25);
    EXPECT_EQ(back.extras.fieldValues.at("soundSpeed"), 14.5);

    vtkNew<vtkXMLPPolyDataReader> reader;
    reader->SetFileName(summary.c_str());
    reader->Update();
    EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 700);
    EXPECT_NE(reader->GetOutput()->GetPointData()->GetArray("densityRate"), nullptr);

    // Piece 2 written again with piece 0's particles: their ids are now in two pieces.
    auto again = set;
    again.keep({0, 1, 2});
    io::Extras three = all;
    three.arrays[0].values.resize(3);
    io::writeParticlePiece<3>(summary, again, 3, 0.25, 0.01, three, 2, 3);
    try {
        io::readParticleFile<3>(summary);
        ADD_FAILURE() << "repeated ids were read";
    } catch (const core::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("particles_0.vtp and in particles_2.vtp"),
                  std::string::npos)
            << e.what();
    }
    fs::remove_all(dir);
}
