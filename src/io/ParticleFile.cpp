// SPDX-License-Identifier: Apache-2.0
#include "ParticleFile.hpp"

#include "core/InputError.hpp"
#include "core/Memory.hpp"
#include "core/OutputError.hpp"
#include "core/Strings.hpp"
#include "core/Version.hpp"

#include <vtkBase64Utilities.h>
#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkIndent.h>
#include <vtkIntArray.h>
#include <vtkLZ4DataCompressor.h>
#include <vtkLZMADataCompressor.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkTypeInt64Array.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUtilities.h>
#include <vtkZLibDataCompressor.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <new>
#include <set>
#include <unordered_map>
#include <vector>

namespace sluice::io {

namespace {

/// What is wrong with the file's arrays for VTK ("" when nothing): an element among the arrays
/// that is no array, a type name or format VTK does not know, a damaged size header of an array's
/// data, or more strings in a string array's data than it has values.
///
/// VTK 9.1's XML reader trusts all of these and ends the process with a signal on each (the
/// fuzzParticleFile findings of fuzz/README.md): it divides by a compressed array's block size,
/// allocates what its block count and sizes claim, and stores every string of the data it reads,
/// past the array's end. VTK's own parser (vtkXMLDataParser) reads the XML and says where the
/// appended data starts; each array's header, appended (at its offset, raw or base64) or inline
/// binary (base64 after its start tag), is read and checked before the reader decompresses it:
/// with a compressor, [blocks, blockSize, lastBlockSize, compressed sizes...] (blocks within the
/// file, block size not 0, no last block without blocks, the uncompressed blocks within the
/// machine's memory); without one, the array's byte count; words of header_type (UInt32 or
/// UInt64), little-endian as written. A string array's data, once its header has passed, is read
/// through the same parser, as the reader would read it (ascii too), and its strings counted.
std::string arrayDamage(const std::filesystem::path& file) {
    vtkNew<vtkXMLDataParser> parser;
    parser->SetFileName(file.c_str());
    parser->SetIgnoreCharacterData(1);
    if (!parser->Parse()) {
        return ""; // not XML: the reader says so itself
    }
    vtkXMLDataElement* root = parser->GetRootElement();
    if (root == nullptr) {
        return "";
    }
    const vtkTypeInt64 start = parser->GetAppendedDataPosition(); // <= 0: no appended data
    const char* headerType = root->GetAttribute("header_type");
    const int word = headerType != nullptr && std::string(headerType) == "UInt64" ? 8 : 4;
    const char* compressor = root->GetAttribute("compressor");
    const bool compressed = compressor != nullptr;
    // The parser reads a string array's data as VTK's reader will, with the header words, byte
    // order and encoding it took from the file, and the file's compressor (VTK's three; with
    // another the reader refuses the file itself).
    std::ifstream dataStream(file, std::ios::binary);
    parser->SetStream(&dataStream);
    vtkSmartPointer<vtkDataCompressor> decompressor;
    if (compressed && std::string(compressor) == "vtkZLibDataCompressor") {
        decompressor = vtkSmartPointer<vtkZLibDataCompressor>::New();
    } else if (compressed && std::string(compressor) == "vtkLZ4DataCompressor") {
        decompressor = vtkSmartPointer<vtkLZ4DataCompressor>::New();
    } else if (compressed && std::string(compressor) == "vtkLZMADataCompressor") {
        decompressor = vtkSmartPointer<vtkLZMADataCompressor>::New();
    }
    parser->SetCompressor(decompressor);
    const auto size = static_cast<vtkTypeInt64>(std::filesystem::file_size(file));
    std::ifstream in(file, std::ios::binary);
    vtkXMLDataElement* appended = root->FindNestedElementWithName("AppendedData");
    const char* encoding = appended != nullptr ? appended->GetAttribute("encoding") : nullptr;
    const bool appendedBase64 = encoding != nullptr && std::string(encoding) == "base64";
    // The first `count` header words of an array's data at `at` (base64: decoded by VTK).
    const auto readWords = [&](vtkTypeInt64 at, bool base64, std::size_t count,
                               std::uint64_t* words) {
        const std::size_t bytes = count * static_cast<std::size_t>(word);
        std::vector<unsigned char> raw(bytes);
        const std::size_t stored = base64 ? (bytes + 2) / 3 * 4 : bytes;
        std::vector<unsigned char> text(stored);
        in.seekg(at);
        if (!in.read(reinterpret_cast<char*>(text.data()), static_cast<std::streamsize>(stored))) {
            in.clear();
            return false;
        }
        if (base64) {
            std::vector<unsigned char> decoded(stored / 4 * 3 + 3);
            if (vtkBase64Utilities::DecodeSafely(text.data(), stored, decoded.data(),
                                                 decoded.size()) < bytes) {
                return false;
            }
            std::copy(decoded.begin(), decoded.begin() + static_cast<std::ptrdiff_t>(bytes),
                      raw.begin());
        } else {
            raw = text;
        }
        for (std::size_t w = 0; w < count; ++w) {
            words[w] = 0;
            for (int b = word - 1; b >= 0; --b) {
                words[w] = (words[w] << 8) |
                           raw[w * static_cast<std::size_t>(word) + static_cast<std::size_t>(b)];
            }
        }
        return true;
    };
    // Where an element's inline data starts, as VTK finds it: past the '>' of its start tag and
    // the white space after it.
    const auto inlineStart = [&](vtkXMLDataElement* e) -> vtkTypeInt64 {
        in.seekg(e->GetXMLByteIndex());
        char c = 0;
        while (in.get(c) && c != '>') {
        }
        while (in.get(c) && std::isspace(static_cast<unsigned char>(c))) {
        }
        const vtkTypeInt64 at = in ? static_cast<vtkTypeInt64>(in.tellg()) - 1 : size;
        in.clear();
        return at;
    };
    std::vector<vtkXMLDataElement*> pending{root};
    while (!pending.empty()) {
        vtkXMLDataElement* e = pending.back();
        pending.pop_back();
        for (int i = 0; i < e->GetNumberOfNestedElements(); ++i) {
            pending.push_back(e->GetNestedElement(i));
        }
        const std::string tag = e->GetName() != nullptr ? e->GetName() : "";
        // VTK reads every element inside these as an array, whatever its name, and dereferences
        // the null array it makes for one without a type (a fuzzParticleFile finding: an element
        // 'DataAry' in FieldData, SIGSEGV in vtkXMLReader::ReadXMLInformation).
        static const std::set<std::string> arrayHolders{
            "FieldData", "PointData", "CellData", "Points", "Verts", "Lines", "Strips", "Polys"};
        if (arrayHolders.count(tag) != 0) {
            for (int i = 0; i < e->GetNumberOfNestedElements(); ++i) {
                const char* inner = e->GetNestedElement(i)->GetName();
                const std::string innerTag = inner != nullptr ? inner : "";
                if (innerTag != "DataArray" && innerTag != "Array") {
                    return "element '" + innerTag + "' inside " + tag +
                           " is no array (DataArray or Array)";
                }
            }
        }
        if (tag != "DataArray" && tag != "Array") {
            continue;
        }
        const char* name = e->GetAttribute("Name");
        const std::string array = std::string("array '") + (name ? name : "?") + "'";
        // VTK 9.1 dereferences the null array it makes for an unknown type name.
        static const std::set<std::string> types{"Int8",   "UInt8", "Int16",  "UInt16",  "Int32",
                                                 "UInt32", "Int64", "UInt64", "Float32", "Float64",
                                                 "String", "Bit",   "IdType", "Char"};
        const char* type = e->GetAttribute("type");
        if (type == nullptr || types.count(type) == 0) {
            return array + " has type '" + (type ? type : "") + "', which is no VTK type";
        }
        const bool strings = std::string(type) == "String";
        const char* format = e->GetAttribute("format");
        // VTK knows three formats; it read an array of format 'appen$ed' (a fuzzParticleFile
        // finding) past the checks below, which then looked at appended data only.
        if (format != nullptr && std::string(format) != "appended" &&
            std::string(format) != "binary" && std::string(format) != "ascii") {
            return array + " has format '" + format +
                   "', which is none of VTK's (ascii, binary, appended)";
        }
        const std::string what = "the data of " + array;
        // The strings of a string array whose header has passed, against its values; `read`
        // reads up to its `bytes` as the reader would.
        const auto stringDamage = [&](std::uint64_t bytes, auto read) -> std::string {
            if (!strings || bytes == 0 || (compressed && decompressor == nullptr)) {
                return "";
            }
            std::vector<char> text(bytes);
            const std::size_t got = read(text.data(), bytes);
            const auto count = std::count(text.begin(), text.begin() + got, '\0');
            vtkTypeInt64 tuples = 0, components = 1;
            e->GetScalarAttribute("NumberOfTuples", tuples);
            e->GetScalarAttribute("NumberOfComponents", components);
            if (count > tuples * components) {
                return what + " holds " + std::to_string(count) + " strings, more than its " +
                       std::to_string(tuples * components) +
                       " values (NumberOfTuples x NumberOfComponents)";
            }
            return "";
        };
        // VTK reads an array's data as appended when it has an offset, whatever its format (a
        // fuzzParticleFile finding: an offset and no format, whose header claimed 3e13 blocks,
        // which VTK allocated a size for), and from offset 0 when the offset is no number (one
        // more: offset ';1', which read another array's data as strings); else as inline binary
        // when its format says so, and as inline ascii otherwise.
        const char* offsetText = e->GetAttribute("offset");
        const bool inlineBinary =
            offsetText == nullptr && format != nullptr && std::string(format) == "binary";
        if (offsetText == nullptr && !inlineBinary) {
            // Ascii: no header; a string array's values are numbers, one per character, which
            // the reader parses into at most one byte for every two of the file.
            const std::string damage = stringDamage(
                static_cast<std::uint64_t>(size) / 2 + 1, [&](char* to, std::size_t n) {
                    return parser->ReadInlineData(e, 1, to, 0, n, VTK_CHAR);
                });
            if (!damage.empty()) {
                return damage;
            }
            continue;
        }
        vtkTypeInt64 offset = 0;
        if (offsetText != nullptr && !e->GetScalarAttribute("offset", offset)) {
            return array + " has offset '" + offsetText + "', which is no number";
        }
        if (offsetText != nullptr && start <= 0) {
            return array + " has an offset, and the file has no AppendedData";
        }
        const vtkTypeInt64 at = inlineBinary ? inlineStart(e) : start + offset;
        const bool base64 = inlineBinary || appendedBase64;
        const std::string missing =
            what + (inlineBinary ? " is cut short" : " lies beyond the end of the file");
        const auto read = [&](char* to, std::size_t n) {
            return inlineBinary ? parser->ReadInlineData(e, 0, to, 0, n, VTK_CHAR)
                                : parser->ReadAppendedData(offset, to, 0, n, VTK_CHAR);
        };
        std::uint64_t head[3] = {0, 0, 0};
        if (offset < 0 || !readWords(at, base64, compressed ? 3 : 1, head)) {
            return missing;
        }
        const std::uint64_t first = head[0];
        if (!compressed) {
            if (first > static_cast<std::uint64_t>(size - at)) {
                return what + " claims " + std::to_string(first) +
                       " bytes, more than the file holds";
            }
            if (const std::string damage = stringDamage(first, read); !damage.empty()) {
                return damage;
            }
            continue;
        }
        const std::uint64_t blockSize = head[1];
        const std::uint64_t lastSize = head[2];
        const auto left = static_cast<std::uint64_t>(size - at) / static_cast<std::uint64_t>(word);
        if (left < 3 || first > left - 3) { // the header's own words: 3 and one per block
            return what + " claims " + std::to_string(first) +
                   " compressed blocks, more than the file holds";
        }
        // VTK 9.1 takes the data's size to be blocks x blockSize, less blockSize, plus the last
        // block's size when that is not 0; for no blocks and a last block of some bytes that
        // wraps round to about 2^64, and it reads block 0 of none (a fuzzParticleFile finding:
        // SIGSEGV in vtkXMLDataParser::ReadBlock).
        if ((first > 0 && (blockSize == 0 || lastSize > blockSize)) ||
            (first == 0 && lastSize != 0)) {
            return what + " has a damaged block header (" + std::to_string(first) +
                   " blocks, block size " + std::to_string(blockSize) + ", last block " +
                   std::to_string(lastSize) + ")";
        }
        // VTK allocates each block's compressed size before it reads it, and the uncompressed
        // size before it inflates it: a claim beyond the file, or beyond the machine, is a
        // damaged header, not a reason to try (under AddressSanitizer the allocation aborts
        // instead of throwing std::bad_alloc). VTK allocates a block of blockSize even for an
        // array of no blocks (a fuzzParticleFile finding).
        if (const std::string over =
                core::exceedsMemory(static_cast<double>(std::max<std::uint64_t>(first, 1)),
                                    static_cast<double>(std::max(blockSize, lastSize)), "blocks");
            !over.empty()) {
            return what + " has a damaged block header: it " + over;
        }
        if (first == 0) {
            continue;
        }
        std::vector<std::uint64_t> sizes(3 + first);
        if (!readWords(at, base64, sizes.size(), sizes.data())) {
            return missing;
        }
        std::uint64_t total = 0;
        for (std::size_t b = 3; b < sizes.size() && total <= static_cast<std::uint64_t>(size);
             ++b) {
            total += std::min<std::uint64_t>(sizes[b], static_cast<std::uint64_t>(size));
        }
        if (total > static_cast<std::uint64_t>(size - at)) {
            return what + " has a damaged block header: its compressed blocks claim " +
                   std::to_string(total) + " bytes or more, more than the file holds";
        }
        if (const std::string damage = stringDamage(
                (first - 1) * blockSize + (lastSize != 0 ? lastSize : blockSize), read);
            !damage.empty()) {
            return damage;
        }
    }
    return "";
}

/// Collects VTK's error and warning messages of one object instead of letting them reach stderr.
class VtkMessages {
public:
    explicit VtkMessages(vtkObject* object) {
        callback_->SetClientData(&text_);
        callback_->SetCallback([](vtkObject*, unsigned long, void* clientData, void* callData) {
            auto* text = static_cast<std::string*>(clientData);
            if (callData && text->empty()) {
                *text = static_cast<const char*>(callData);
            }
        });
        object->AddObserver(vtkCommand::ErrorEvent, callback_);
        object->AddObserver(vtkCommand::WarningEvent, callback_);
    }
    const std::string& text() const { return text_; }

private:
    std::string text_;
    vtkNew<vtkCallbackCommand> callback_;
};

/// The last line of VTK's messages, without the address VTK prints after a class name
/// ("vtkXMLPolyDataReader (0x55e6...): ..."), which means nothing to a user.
std::string firstLine(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) {
        s.pop_back();
    }
    const auto pos = s.rfind('\n');
    std::string line = pos == std::string::npos ? s : s.substr(pos + 1);
    const auto open = line.find(" (0x");
    const auto close = open == std::string::npos ? open : line.find(')', open);
    if (close != std::string::npos) {
        line.erase(open, close - open + 1);
    }
    return line;
}

vtkSmartPointer<vtkDoubleArray> doubleArray(const char* name, int components, vtkIdType n) {
    auto a = vtkSmartPointer<vtkDoubleArray>::New();
    a->SetName(name);
    a->SetNumberOfComponents(components);
    a->SetNumberOfTuples(n);
    return a;
}

void addFieldValue(vtkFieldData* fd, const char* name, double value) {
    auto a = vtkSmartPointer<vtkDoubleArray>::New();
    a->SetName(name);
    a->SetNumberOfTuples(1);
    a->SetValue(0, value);
    fd->AddArray(a);
}

} // namespace

namespace {

/// Whether `file` ends with "</VTKFile>" and a newline, as a whole VTK XML file does.
bool endsWithClosingTag(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary | std::ios::ate);
    const std::string tag = "</VTKFile>\n";
    const auto size = static_cast<std::streamoff>(in.tellg());
    if (!in || size < static_cast<std::streamoff>(tag.size())) {
        return false;
    }
    in.seekg(size - static_cast<std::streamoff>(tag.size()));
    std::string tail(tag.size(), '\0');
    in.read(tail.data(), static_cast<std::streamsize>(tail.size()));
    return in && tail == tag;
}

} // namespace

namespace {

/// The first `count` particles of `set` as the case format's PolyData.
template <int Dim>
vtkSmartPointer<vtkPolyData> particlePolyData(const particles::ParticleSet<Dim>& set,
                                              std::size_t count, double time,
                                              double particleSpacing, const Extras& extras) {
    const auto n = static_cast<vtkIdType>(count);
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(n);
    vtkNew<vtkCellArray> vertices;
    vertices->AllocateExact(n, n);
    auto velocity = doubleArray("velocity", 3, n);
    auto density = doubleArray("density", 1, n);
    auto pressure = doubleArray("pressure", 1, n);
    auto mass = doubleArray("mass", 1, n);
    vtkNew<vtkIntArray> kind;
    kind->SetName("kind");
    kind->SetNumberOfTuples(n);
    vtkNew<vtkTypeInt64Array> id;
    id->SetName("id");
    id->SetNumberOfTuples(n);

    for (vtkIdType i = 0; i < n; ++i) {
        const auto& x = set.position[i];
        const auto& v = set.velocity[i];
        points->SetPoint(i, x[0], x[1], Dim == 3 ? x[Dim - 1] : 0.0);
        velocity->SetTuple3(i, v[0], v[1], Dim == 3 ? v[Dim - 1] : 0.0);
        density->SetValue(i, set.density[i]);
        pressure->SetValue(i, set.pressure[i]);
        mass->SetValue(i, set.mass[i]);
        kind->SetValue(i, set.kind[i]);
        id->SetValue(i, set.id[i]);
        vertices->InsertNextCell(1, &i);
    }

    auto poly = vtkSmartPointer<vtkPolyData>::New();
    poly->SetPoints(points);
    poly->SetVerts(vertices);
    vtkPointData* pd = poly->GetPointData();
    pd->AddArray(velocity);
    pd->AddArray(density);
    pd->AddArray(pressure);
    pd->AddArray(mass);
    pd->AddArray(kind);
    pd->AddArray(id);
    for (const auto& e : extras.arrays) {
        if (e.values.size() != count * static_cast<std::size_t>(e.components)) {
            throw std::logic_error("extra array '" + e.name + "' has the wrong size");
        }
        auto a = doubleArray(e.name.c_str(), e.components, n);
        for (vtkIdType i = 0; i < n * e.components; ++i) {
            a->SetValue(i, e.values[static_cast<std::size_t>(i)]);
        }
        pd->AddArray(a);
    }
    addFieldValue(poly->GetFieldData(), "TimeValue", time);
    addFieldValue(poly->GetFieldData(), "particleSpacing", particleSpacing);
    for (const auto& [key, value] : extras.fieldValues) {
        addFieldValue(poly->GetFieldData(), key.c_str(), value);
    }
    // Which Sluice wrote the file (a string array: readers of numbers pass over it).
    auto writtenBy = vtkSmartPointer<vtkStringArray>::New();
    writtenBy->SetName("SluiceVersion");
    writtenBy->InsertNextValue(core::versionLine());
    poly->GetFieldData()->AddArray(writtenBy);
    for (const auto& [key, value] : extras.fieldStrings) {
        auto a = vtkSmartPointer<vtkStringArray>::New();
        a->SetName(key.c_str());
        a->InsertNextValue(value);
        poly->GetFieldData()->AddArray(a);
    }
    for (const auto& r : extras.regions) {
        auto a = vtkSmartPointer<vtkDoubleArray>::New();
        a->SetName(("region:" + r.name).c_str());
        a->SetNumberOfTuples(2);
        a->SetValue(0, static_cast<double>(r.firstId));
        a->SetValue(1, static_cast<double>(r.count));
        poly->GetFieldData()->AddArray(a);
    }
    if (!extras.regions.empty()) {
        auto names = vtkSmartPointer<vtkStringArray>::New();
        names->SetName("regionNames");
        for (const auto& r : extras.regions) {
            names->InsertNextValue(r.name);
        }
        poly->GetFieldData()->AddArray(names);
        vtkNew<vtkIntArray> region;
        region->SetName("region");
        region->SetNumberOfTuples(n);
        for (vtkIdType i = 0; i < n; ++i) {
            int index = -1;
            for (std::size_t r = 0; r < extras.regions.size() && index < 0; ++r) {
                index = extras.regions[r].contains(set.id[static_cast<std::size_t>(i)])
                            ? static_cast<int>(r)
                            : -1;
            }
            region->SetValue(i, index);
        }
        pd->AddArray(region);
    }
    return poly;
}

/// Writes with `writer` (a PolyData writer, serial or parallel) in the case format's encoding,
/// into `file`, and checks that all of it was written.
template <class Writer>
void writeChecked(Writer& writer, const std::filesystem::path& file, vtkPolyData* poly,
                  const std::filesystem::path& written) {
    VtkMessages messages(writer);
    writer->SetFileName(file.c_str());
    writer->SetInputData(poly);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetCompressorTypeToZLib();
    writer->SetHeaderTypeToUInt64();
    // VTK does not notice every failed write (a file size limit cut its appended data short and
    // Write() still returned 1): the file must end with the closing tag it writes last.
    if (writer->Write() != 1 || !messages.text().empty() || !endsWithClosingTag(written)) {
        const bool full =
            writer->GetErrorCode() == vtkErrorCode::OutOfDiskSpaceError || messages.text().empty();
        throw core::OutputError(
            "cannot write " + file.string() + ": " +
            (full ? std::string("the disk is full or a file size limit was reached")
                  : firstLine(messages.text())));
    }
}

} // namespace

template <int Dim>
void writeParticleFile(const std::filesystem::path& file, const particles::ParticleSet<Dim>& set,
                       double time, double particleSpacing, const Extras& extras) {
    const auto poly = particlePolyData(set, set.size(), time, particleSpacing, extras);
    vtkNew<vtkXMLPolyDataWriter> writer;
    writeChecked(writer, file, poly, file);
}

template <int Dim>
void writeParticlePiece(const std::filesystem::path& file, const particles::ParticleSet<Dim>& set,
                        std::size_t count, double time, double particleSpacing,
                        const Extras& extras, int piece, int pieces) {
    const auto poly = particlePolyData(set, count, time, particleSpacing, extras);
    const auto own = pieceFile(file, piece);
    vtkNew<vtkXMLPolyDataWriter> writer;
    writeChecked(writer, own, poly, own);
    if (piece != 0) {
        return;
    }
    // The summary, as VTK's parallel PolyData reader (and ParaView) reads it: the point arrays
    // each piece has, and the pieces. (VTK's own parallel writer lists only the pieces of the
    // process that writes the summary unless it has a controller, whose collectives would have
    // to match the solver's.)
    vtkNew<vtkXMLDataElement> root;
    root->SetName("VTKFile");
    root->SetAttribute("type", "PPolyData");
    root->SetAttribute("version", "1.0");
    root->SetAttribute("byte_order", "LittleEndian");
    root->SetAttribute("header_type", "UInt64");
    vtkNew<vtkXMLDataElement> grid;
    grid->SetName("PPolyData");
    grid->SetAttribute("GhostLevel", "0");
    const auto describe = [](vtkDataArray* a) {
        vtkNew<vtkXMLDataElement> e;
        e->SetName("PDataArray");
        e->SetAttribute("type", a->GetDataType() == VTK_DOUBLE  ? "Float64"
                                : a->GetDataType() == VTK_INT   ? "Int32"
                                : a->GetDataType() == VTK_FLOAT ? "Float32"
                                                                : "Int64");
        if (a->GetName()) {
            e->SetAttribute("Name", a->GetName());
        }
        e->SetIntAttribute("NumberOfComponents", a->GetNumberOfComponents());
        return e;
    };
    vtkNew<vtkXMLDataElement> pointData;
    pointData->SetName("PPointData");
    vtkPointData* pd = poly->GetPointData();
    for (int a = 0; a < pd->GetNumberOfArrays(); ++a) {
        pointData->AddNestedElement(describe(pd->GetArray(a)));
    }
    grid->AddNestedElement(pointData);
    vtkNew<vtkXMLDataElement> points;
    points->SetName("PPoints");
    auto coordinates = describe(poly->GetPoints()->GetData());
    coordinates->SetAttribute("Name", "Points");
    points->AddNestedElement(coordinates);
    grid->AddNestedElement(points);
    for (int p = 0; p < pieces; ++p) {
        vtkNew<vtkXMLDataElement> e;
        e->SetName("Piece");
        e->SetAttribute("Source", pieceFile(file, p).filename().c_str());
        grid->AddNestedElement(e);
    }
    root->AddNestedElement(grid);
    std::ofstream out(file);
    out << "<?xml version=\"1.0\"?>\n";
    vtkIndent indent;
    vtkXMLUtilities::FlattenElement(root, out, &indent, 0); // ends with a newline
    out.close();
    if (!out || !endsWithClosingTag(file)) {
        throw core::OutputError("cannot write " + file.string() +
                                ": the disk is full or a file size limit was reached");
    }
}

std::filesystem::path pieceFile(const std::filesystem::path& summary, int piece) {
    return summary.parent_path() / (summary.stem().string() + "_" + std::to_string(piece) + ".vtp");
}

namespace {

template <int Dim>
ParticleFile<Dim> readOneFile(const std::filesystem::path& file, bool mayBeEmpty) {
    const std::string name = file.string();
    const auto fail = [&name](const std::string& what) -> core::InputError {
        return core::InputError(name, 0, "", what);
    };
    if (std::filesystem::is_directory(file)) {
        throw fail("the particle file cannot be read: it is a directory");
    }
    {
        std::ifstream probe(file);
        if (!probe) {
            throw fail(std::filesystem::exists(file) ? "the particle file cannot be read"
                                                     : "the particle file does not exist");
        }
        std::string head(64, '\0');
        probe.read(head.data(), static_cast<std::streamsize>(head.size()));
        head.resize(static_cast<std::size_t>(probe.gcount()));
        if (head.find("<?xml") == std::string::npos && head.find("<VTKFile") == std::string::npos) {
            throw fail("expected a VTK XML PolyData file (<VTKFile type=\"PolyData\">), found "
                       "something else");
        }
    }

    vtkNew<vtkXMLPolyDataReader> reader;
    VtkMessages messages(reader);
    reader->SetFileName(file.c_str());
    // VTK's internal parser objects log their own errors; the reader's observer gets the one
    // that matters, so VTK's log is kept off the user's terminal.
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
    // The header first: a claim of more points than this machine holds is refused before VTK
    // allocates for it, and a data block whose (damaged) size header asks for more memory than
    // there is ends in std::bad_alloc inside VTK, which is this file's fault, not the run's.
    if (const std::string damage = arrayDamage(file); !damage.empty()) {
        throw fail("VTK cannot read it as XML PolyData: " + damage);
    }
    try {
        reader->UpdateInformation();
        if (messages.text().empty()) {
            const double claimed = static_cast<double>(reader->GetNumberOfPoints());
            if (const std::string why = core::exceedsMemory(claimed, 200.0, "particles");
                !why.empty()) {
                throw fail("its header claims " + core::formatNumber(claimed) +
                           " points: reading them " + why +
                           "; the file is damaged or not what it should be");
            }
        }
        reader->Update();
    } catch (const std::bad_alloc&) {
        throw fail("VTK cannot read it as XML PolyData: its data asks for more memory than "
                   "this machine has (a damaged block header?)");
    }
    vtkPolyData* poly = reader->GetOutput();
    if (!messages.text().empty() || poly == nullptr) {
        throw fail("VTK cannot read it as XML PolyData: " + firstLine(messages.text()));
    }
    const vtkIdType n = poly->GetNumberOfPoints();
    if (n == 0 && !mayBeEmpty) {
        throw fail("expected particles, found no points");
    }

    vtkPointData* pd = poly->GetPointData();
    const auto array = [&](const char* arrayName, int components) -> vtkDataArray* {
        vtkDataArray* a = pd->GetArray(arrayName);
        if (a == nullptr) {
            throw fail("the point-data array '" + std::string(arrayName) +
                       "' is missing (the case format requires velocity, density, pressure, "
                       "mass, kind and id)");
        }
        if (a->GetNumberOfComponents() != components) {
            throw fail("array '" + std::string(arrayName) + "': expected " +
                       std::to_string(components) + " component(s), found " +
                       std::to_string(a->GetNumberOfComponents()));
        }
        return a;
    };
    vtkDataArray* velocity = array("velocity", 3);
    vtkDataArray* density = array("density", 1);
    vtkDataArray* pressure = array("pressure", 1);
    vtkDataArray* mass = array("mass", 1);
    vtkDataArray* kind = array("kind", 1);
    vtkDataArray* id = array("id", 1);

    ParticleFile<Dim> out;
    auto& set = out.particles;
    set.resize(static_cast<std::size_t>(n));
    const auto bad = [&](vtkIdType i, const std::string& what) -> core::InputError {
        return fail("particle " + std::to_string(i) + " (id " +
                    std::to_string(static_cast<long long>(id->GetComponent(i, 0))) + "): " + what);
    };
    std::unordered_map<std::int64_t, vtkIdType> seen;
    seen.reserve(static_cast<std::size_t>(n));
    for (vtkIdType i = 0; i < n; ++i) {
        double x[3];
        poly->GetPoint(i, x);
        double v[3];
        velocity->GetTuple(i, v);
        for (int k = 0; k < 3; ++k) {
            if (!std::isfinite(x[k])) {
                throw bad(i, "its position is not finite");
            }
            if (!std::isfinite(v[k])) {
                throw bad(i, "its velocity is not finite");
            }
        }
        if (Dim == 2 && (x[2] != 0.0 || v[2] != 0.0)) {
            throw bad(i, "a 2D case needs z = 0 in position and velocity, found z = " +
                             std::to_string(x[2]));
        }
        const double rho = density->GetComponent(i, 0);
        const double p = pressure->GetComponent(i, 0);
        const double m = mass->GetComponent(i, 0);
        const double k = kind->GetComponent(i, 0);
        const double ident = id->GetComponent(i, 0);
        if (!std::isfinite(p)) {
            throw bad(i, "its pressure is not finite");
        }
        if (!(rho > 0.0) || !std::isfinite(rho)) {
            throw bad(i, "expected a positive density, found " + std::to_string(rho));
        }
        if (!(m > 0.0) || !std::isfinite(m)) {
            throw bad(i, "expected a positive mass, found " + std::to_string(m));
        }
        if (k != 0.0 && k != 1.0 && k != 2.0) {
            throw bad(i, "expected kind 0 (fluid), 1 (wall) or 2 (moving wall), found " +
                             std::to_string(k));
        }
        const auto ident64 = static_cast<std::int64_t>(ident);
        if (static_cast<double>(ident64) != ident) {
            throw bad(i, "its id is not an integer");
        }
        const auto [it, inserted] = seen.emplace(ident64, i);
        if (!inserted) {
            throw bad(i, "its id is also the id of particle " + std::to_string(it->second) +
                             "; ids must be unique");
        }
        for (int c = 0; c < Dim; ++c) {
            set.position[i][c] = x[c];
            set.velocity[i][c] = v[c];
        }
        set.density[i] = rho;
        set.pressure[i] = p;
        set.mass[i] = m;
        set.kind[i] = static_cast<std::int32_t>(k);
        set.id[i] = ident64;
    }

    for (int a = 0; a < pd->GetNumberOfArrays(); ++a) {
        vtkDataArray* source = pd->GetArray(a);
        const std::string arrayName = source && source->GetName() ? source->GetName() : "";
        if (source == nullptr || arrayName.empty() || arrayName == "velocity" ||
            arrayName == "density" || arrayName == "pressure" || arrayName == "mass" ||
            arrayName == "kind" || arrayName == "id" || arrayName == "region") {
            continue; // region: written from the ids and the regions each time
        }
        ExtraArray extra{arrayName, source->GetNumberOfComponents(), {}};
        extra.values.resize(static_cast<std::size_t>(n * extra.components));
        for (vtkIdType i = 0; i < n; ++i) {
            for (int c = 0; c < extra.components; ++c) {
                extra.values[static_cast<std::size_t>(i * extra.components + c)] =
                    source->GetComponent(i, c);
            }
        }
        out.extras.arrays.push_back(std::move(extra));
    }

    vtkFieldData* fd = poly->GetFieldData();
    for (int a = 0; fd && a < fd->GetNumberOfArrays(); ++a) {
        vtkDataArray* source = fd->GetArray(a);
        if (source == nullptr || source->GetName() == nullptr || source->GetNumberOfTuples() < 1) {
            continue;
        }
        const std::string key = source->GetName();
        const double value = source->GetComponent(0, 0);
        if (key.rfind("region:", 0) == 0 && source->GetNumberOfTuples() == 2) {
            out.extras.regions.push_back({key.substr(7), static_cast<std::int64_t>(value),
                                          static_cast<std::int64_t>(source->GetComponent(1, 0))});
        } else if (key == "TimeValue") {
            out.time = value;
        } else if (key == "particleSpacing") {
            out.particleSpacing = value;
        } else {
            out.extras.fieldValues[key] = value;
        }
    }
    return out;
}

/// The pieces a .pvtp lists (<Piece Source="..."/>), relative to its directory.
std::vector<std::filesystem::path> pieceSources(const std::filesystem::path& file) {
    const auto fail = [&](const std::string& what) {
        return core::InputError(file.string(), 0, "", what);
    };
    if (!std::filesystem::exists(file)) {
        throw fail("the particle file does not exist");
    }
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
    vtkSmartPointer<vtkXMLDataElement> root;
    root.TakeReference(vtkXMLUtilities::ReadElementFromFile(file.c_str()));
    if (!root || std::string(root->GetName()) != "VTKFile" ||
        root->GetAttribute("type") == nullptr ||
        std::string(root->GetAttribute("type")) != "PPolyData") {
        throw fail("expected a VTK parallel PolyData file (<VTKFile type=\"PPolyData\">)");
    }
    vtkXMLDataElement* grid = root->FindNestedElementWithName("PPolyData");
    std::vector<std::filesystem::path> pieces;
    for (int i = 0; grid && i < grid->GetNumberOfNestedElements(); ++i) {
        vtkXMLDataElement* e = grid->GetNestedElement(i);
        if (std::string(e->GetName()) != "Piece") {
            continue;
        }
        const char* source = e->GetAttribute("Source");
        if (source == nullptr || std::filesystem::path(source).is_absolute() ||
            std::string(source).find("..") != std::string::npos) {
            throw fail("a <Piece> without a Source in its own directory");
        }
        pieces.push_back(file.parent_path() / source);
    }
    if (pieces.empty()) {
        throw fail("expected <Piece Source=...> elements, found none");
    }
    return pieces;
}

/// The pieces of a parallel run's particles.pvtp, one after the other, as one file: each is a
/// whole particle file (checked as one); field values and regions are the first piece's.
template <int Dim>
ParticleFile<Dim> readPieces(const std::filesystem::path& file) {
    ParticleFile<Dim> out;
    std::unordered_map<std::int64_t, std::string> seen;
    bool first = true;
    for (const auto& source : pieceSources(file)) {
        auto piece = readOneFile<Dim>(source, true);
        auto& set = out.particles;
        for (std::size_t i = 0; i < piece.particles.size(); ++i) {
            const auto& p = piece.particles;
            const auto [it, inserted] = seen.emplace(p.id[i], source.filename().string());
            if (!inserted) {
                throw core::InputError(file.string(), 0, "",
                                       "the id " + std::to_string(p.id[i]) + " is in " +
                                           it->second + " and in " + source.filename().string() +
                                           "; ids must be unique");
            }
            set.add(p.position[i], p.velocity[i], p.density[i], p.pressure[i], p.mass[i],
                    p.kindOf(i), p.id[i]);
        }
        if (first) {
            out.time = piece.time;
            out.particleSpacing = piece.particleSpacing;
            out.extras = piece.extras;
            first = false;
            continue;
        }
        for (auto& a : out.extras.arrays) {
            const ExtraArray* more = piece.extras.array(a.name);
            if (more == nullptr || more->components != a.components) {
                throw core::InputError(source.string(), 0, "",
                                       "the array '" + a.name +
                                           "' of the first piece is missing "
                                           "or has another component count");
            }
            a.values.insert(a.values.end(), more->values.begin(), more->values.end());
        }
    }
    if (out.particles.empty()) {
        throw core::InputError(file.string(), 0, "", "expected particles, found no points");
    }
    out.particles.shrinkToFit();
    return out;
}

} // namespace

template <int Dim>
ParticleFile<Dim> readParticleFile(const std::filesystem::path& file) {
    if (file.extension() == ".pvtp") {
        return readPieces<Dim>(file);
    }
    return readOneFile<Dim>(file, false);
}

template void writeParticleFile<2>(const std::filesystem::path&, const particles::ParticleSet<2>&,
                                   double, double, const Extras&);
template void writeParticleFile<3>(const std::filesystem::path&, const particles::ParticleSet<3>&,
                                   double, double, const Extras&);
template void writeParticlePiece<2>(const std::filesystem::path&, const particles::ParticleSet<2>&,
                                    std::size_t, double, double, const Extras&, int, int);
template void writeParticlePiece<3>(const std::filesystem::path&, const particles::ParticleSet<3>&,
                                    std::size_t, double, double, const Extras&, int, int);
template ParticleFile<2> readParticleFile<2>(const std::filesystem::path&);
template ParticleFile<3> readParticleFile<3>(const std::filesystem::path&);

} // namespace sluice::io
