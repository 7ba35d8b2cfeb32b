// SPDX-License-Identifier: Apache-2.0
// particleGen's geometry (issue 17): surfaces read from files VTK writes here, 2D polygons,
// transforms, subtraction and intersection, wall normals, and the errors of bad geometry.

#include "core/InputError.hpp"
#include "generation/ParticleGenerator.hpp"
#include "generation/RegionShapes.hpp"

#include <gtest/gtest.h>
#include <vtkCubeSource.h>
#include <vtkOBJWriter.h>
#include <vtkPLYWriter.h>
#include <vtkParametricFunctionSource.h>
#include <vtkParametricTorus.h>
#include <vtkPolyData.h>
#include <vtkReverseSense.h>
#include <vtkSTLWriter.h>
#include <vtkSphereSource.h>
#include <vtkTriangleFilter.h>
#include <vtkXMLPolyDataWriter.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>

#include <unistd.h>

using namespace sluice;
namespace fs = std::filesystem;

namespace {

/// A scratch case directory with constant/geometry/, removed at the end.
class GeometryCase {
public:
    explicit GeometryCase(const std::string& name)
        : dir_(fs::temp_directory_path() /
               ("sluice_geometry_" + name + "_" + std::to_string(::getpid()))) {
        fs::remove_all(dir_);
        fs::create_directories(dir_ / "constant" / "geometry");
        fs::create_directories(dir_ / "system");
    }
    ~GeometryCase() { fs::remove_all(dir_); }
    GeometryCase(const GeometryCase&) = delete;
    GeometryCase& operator=(const GeometryCase&) = delete;

    fs::path geometry(const std::string& file) const {
        return dir_ / "constant" / "geometry" / file;
    }

    void write(const std::string& file, vtkPolyData* surface) const {
        const fs::path path = geometry(file);
        const std::string ext = path.extension().string();
        if (ext == ".stl" || ext == ".STL") {
            vtkNew<vtkSTLWriter> w;
            w->SetFileName(path.c_str());
            w->SetInputData(surface);
            if (ext == ".STL") {
                w->SetFileTypeToASCII();
            } else {
                w->SetFileTypeToBinary();
            }
            w->Write();
        } else if (ext == ".obj") {
            vtkNew<vtkOBJWriter> w;
            w->SetFileName(path.c_str());
            w->SetInputData(surface);
            w->Write();
        } else if (ext == ".ply") {
            vtkNew<vtkPLYWriter> w;
            w->SetFileName(path.c_str());
            w->SetInputData(surface);
            w->Write();
        } else {
            vtkNew<vtkXMLPolyDataWriter> w;
            w->SetFileName(path.c_str());
            w->SetInputData(surface);
            w->Write();
        }
    }

    template <int Dim>
    generation::GeneratedParticles<Dim> generate(const std::string& yaml) const {
        const auto dict =
            core::Dictionary::fromString(yaml, (dir_ / "system" / "particleDict").string());
        io::FluidProperties fluid;
        fluid.density = 1000.0;
        fluid.soundSpeed = 50.0;
        fluid.gravity =
            Dim == 3 ? Eigen::Vector3d(0.0, 0.0, -9.81) : Eigen::Vector3d(0.0, -9.81, 0.0);
        return generation::generateParticles<Dim>(dict, fluid, io::SphDict::EquationOfState{});
    }

    template <int Dim>
    std::string errorOf(const std::string& yaml) const {
        try {
            generate<Dim>(yaml);
        } catch (const core::InputError& e) {
            return e.what();
        }
        return "no error";
    }

private:
    fs::path dir_;
};

vtkSmartPointer<vtkPolyData> sphere(double radius, const Eigen::Vector3d& centre,
                                    int resolution = 128) {
    vtkNew<vtkSphereSource> s;
    s->SetRadius(radius);
    s->SetCenter(centre.x(), centre.y(), centre.z());
    s->SetThetaResolution(resolution);
    s->SetPhiResolution(resolution);
    s->Update();
    return s->GetOutput();
}

vtkSmartPointer<vtkPolyData> cube(const Eigen::Vector3d& min, const Eigen::Vector3d& max) {
    vtkNew<vtkCubeSource> c;
    c->SetBounds(min.x(), max.x(), min.y(), max.y(), min.z(), max.z());
    vtkNew<vtkTriangleFilter> t;
    t->SetInputConnection(c->GetOutputPort());
    t->Update();
    return t->GetOutput();
}

std::string fill(const std::string& file, double dx, const std::string& extra = "") {
    return "dimensions: 3\nparticleSpacing: " + std::to_string(dx) +
           "\nregions:\n  - name: body\n    kind: fluid\n    surface: {file: " + file + "}\n" +
           extra;
}

/// The largest angle [degrees] between a particle's normal and `expected(x)`, over wall particles.
template <int Dim, class F>
double worstNormalAngle(const generation::GeneratedParticles<Dim>& g, F&& expected) {
    double worst = 0.0;
    for (std::size_t i = 0; i < g.particles.size(); ++i) {
        if (g.particles.kindOf(i) == particles::Kind::fluid) {
            continue;
        }
        Eigen::Vector3d x = Eigen::Vector3d::Zero();
        x.template head<Dim>() = g.particles.position[i];
        const double c = std::clamp(g.normal[i].dot(expected(x).normalized()), -1.0, 1.0);
        worst = std::max(worst, std::acos(c) * 180.0 / std::numbers::pi);
    }
    return worst;
}

} // namespace

TEST(Geometry, AFilledSphereHoldsItsVolumeWithinOnePercentAtTwentyParticlesPerRadius) {
    GeometryCase c("sphere");
    const double r = 0.1;
    const double dx = r / 20.0;
    c.write("ball.stl", sphere(r, {0.31, 0.27, 0.22}));
    const auto g = c.generate<3>(fill("ball.stl", dx));
    const double exact = 4.0 / 3.0 * std::numbers::pi * r * r * r;
    const double particles = static_cast<double>(g.particles.size()) * dx * dx * dx;
    std::printf("sphere r = 20 dx: %zu particles, volume %+.3f %% of 4/3 pi r^3; enclosed "
                "volume of the triangulated surface %+.3f %%\n",
                g.particles.size(), 100.0 * (particles / exact - 1.0),
                100.0 * (*g.regions[0].shapeVolume / exact - 1.0));
    EXPECT_LT(std::abs(particles / exact - 1.0), 0.01);
    EXPECT_LT(std::abs(*g.regions[0].shapeVolume / exact - 1.0), 0.005);
}

TEST(Geometry, AFilledTorusHoldsItsVolumeWithinOnePercentAtTwentyParticlesPerRadius) {
    GeometryCase c("torus");
    const double ring = 0.25;
    const double tube = 0.1;
    const double dx = tube / 20.0;
    vtkNew<vtkParametricTorus> torus;
    torus->SetRingRadius(ring);
    torus->SetCrossSectionRadius(tube);
    vtkNew<vtkParametricFunctionSource> source;
    source->SetParametricFunction(torus);
    source->SetUResolution(256);
    source->SetVResolution(128);
    source->Update();
    c.write("torus.vtp", source->GetOutput());
    const auto g = c.generate<3>(fill("torus.vtp", dx));
    const double exact = 2.0 * std::numbers::pi * std::numbers::pi * ring * tube * tube;
    const double particles = static_cast<double>(g.particles.size()) * dx * dx * dx;
    std::printf("torus R = 0.25, r = 0.1 = 20 dx: %zu particles, volume %+.3f %% of 2 pi^2 R "
                "r^2\n",
                g.particles.size(), 100.0 * (particles / exact - 1.0));
    EXPECT_LT(std::abs(particles / exact - 1.0), 0.01);
}

TEST(Geometry, EveryFileFormatFillsTheSameSites) {
    GeometryCase c("formats");
    const auto ball = sphere(0.05, {0.1, 0.1, 0.1}, 48);
    std::set<std::size_t> counts;
    for (const std::string file : {"b.stl", "a.STL", "b.obj", "b.ply", "b.vtp"}) {
        c.write(file, ball);
        const auto g = c.generate<3>(fill(file, 0.01));
        counts.insert(g.particles.size());
        EXPECT_GT(g.particles.size(), 400u) << file;
    }
    EXPECT_EQ(counts.size(), 1u) << "the formats disagree";
}

TEST(Geometry, AnInsideOutSurfaceIsTurnedAndFillsTheSameSites) {
    GeometryCase c("insideOut");
    const auto ball = sphere(0.05, {0.1, 0.1, 0.1}, 48);
    vtkNew<vtkReverseSense> reverse;
    reverse->SetInputData(ball);
    reverse->ReverseCellsOn();
    reverse->Update();
    c.write("ball.stl", ball);
    c.write("inverted.stl", reverse->GetOutput());
    const auto right = c.generate<3>(fill("ball.stl", 0.01));
    testing::internal::CaptureStderr();
    const auto turned = c.generate<3>(fill("inverted.stl", 0.01));
    const std::string warning = testing::internal::GetCapturedStderr();
    EXPECT_EQ(turned.particles.size(), right.particles.size());
    EXPECT_NE(warning.find("faced inward or against their neighbours"), std::string::npos)
        << warning;
}

TEST(Geometry, ACubeSurfaceFillsWhatTheBoxFills) {
    // A surface whose faces are lattice planes holds the box's sites exactly: the lattice
    // site (i + 1/2) dx never lies on the face, so the signed distance decides each alike.
    GeometryCase c("cube");
    c.write("cube.stl", cube({0.1, 0.2, 0.0}, {0.5, 0.4, 0.3}));
    const auto surface = c.generate<3>(fill("cube.stl", 0.02));
    const auto box =
        c.generate<3>("dimensions: 3\nparticleSpacing: 0.02\nregions:\n"
                      "  - {name: b, box: {min: [0.1, 0.2, 0], max: [0.5, 0.4, 0.3]}}\n");
    ASSERT_EQ(surface.particles.size(), box.particles.size());
    for (std::size_t i = 0; i < box.particles.size(); ++i) {
        EXPECT_EQ(surface.particles.position[i], box.particles.position[i]);
    }
}

TEST(Geometry, AShellLinesAContainerWithNormalsIntoItsFluid) {
    GeometryCase c("shell");
    const Eigen::Vector3d centre(0.5, 0.5, 0.5);
    c.write("tank.stl", sphere(0.2, centre));
    const auto g = c.generate<3>("dimensions: 3\nparticleSpacing: 0.01\nregions:\n"
                                 "  - name: water\n    box: {min: [0, 0, 0], max: [1, 1, 0.5]}\n"
                                 "    intersect: [inside]\n"
                                 "  - name: inside\n    kind: void\n    surface: {file: tank.stl}\n"
                                 "  - name: tank\n    kind: wall\n"
                                 "    surface: {file: tank.stl, fill: shell, layers: 3, side: "
                                 "outside}\n");
    ASSERT_EQ(g.regions.size(), 2u) << "a void region fills nothing";
    const double cell = 1e-6;
    const double half = 2.0 / 3.0 * std::numbers::pi * std::pow(0.2, 3);
    EXPECT_LT(std::abs(g.regions[0].count * cell / half - 1.0), 0.01);
    const double shell = 4.0 / 3.0 * std::numbers::pi * (std::pow(0.23, 3) - std::pow(0.2, 3));
    EXPECT_LT(std::abs(g.regions[1].count * cell / shell - 1.0), 0.02);
    const double angle = worstNormalAngle(g, [&](const Eigen::Vector3d& x) { return centre - x; });
    std::printf("sphere tank: %zu fluid, %zu wall particles (%+.2f %% of the shell's volume), "
                "wall normals within %.2f degrees of the inward radius\n",
                g.regions[0].count, g.regions[1].count,
                100.0 * (g.regions[1].count * cell / shell - 1.0), angle);
    EXPECT_LT(angle, 5.0);
}

TEST(Geometry, BoxWallNormalsPointIntoTheTankAndAlongTheDiagonalAtCorners) {
    GeometryCase c("boxWalls");
    const auto g =
        c.generate<2>("dimensions: 2\nparticleSpacing: 0.1\nregions:\n"
                      "  - {name: water, box: {min: [0, 0], max: [1, 1]}}\n"
                      "  - {name: tank, kind: wall, boxWalls: {min: [0, 0], max: [1, 1.2], "
                      "layers: 2, open: [ymax]}}\n");
    const Eigen::AlignedBox3d inner(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1.2, 0));
    std::size_t corners = 0;
    for (std::size_t i = 0; i < g.particles.size(); ++i) {
        Eigen::Vector3d x = Eigen::Vector3d::Zero();
        x.head<2>() = g.particles.position[i];
        const Eigen::Vector3d n = g.normal[i];
        if (g.particles.kindOf(i) == particles::Kind::fluid) {
            EXPECT_EQ(n.norm(), 0.0);
            continue;
        }
        // From the wall particle to the nearest point of the tank: a face's normal, and at a
        // corner the direction to the corner (the diagonal for the sites on it).
        const Eigen::Vector3d onTank = x.cwiseMax(inner.min()).cwiseMin(inner.max());
        EXPECT_LT((n - (onTank - x).normalized()).norm(), 1e-12) << x.transpose();
        if (std::abs(std::abs(x.x() - onTank.x()) - std::abs(x.y() - onTank.y())) < 1e-12) {
            EXPECT_NEAR(std::abs(n.x()), std::abs(n.y()), 1e-12);
            ++corners;
        }
    }
    EXPECT_EQ(corners, 4u) << "two layers: two sites on each bottom corner's diagonal";
}

TEST(Geometry, APolygonFillsItsAreaAndItsEdgesNormalsFaceOut) {
    GeometryCase c("polygon");
    // A regular 64-gon of radius 0.2 at 20 particles per radius, as an obstacle.
    std::string points;
    const int n = 64;
    for (int k = 0; k < n; ++k) {
        const double a = 2.0 * std::numbers::pi * k / n;
        points += std::string(k ? ", " : "") + "[" + std::to_string(0.5 + 0.2 * std::cos(a)) +
                  ", " + std::to_string(0.5 + 0.2 * std::sin(a)) + "]";
    }
    const auto g =
        c.generate<2>("dimensions: 2\nparticleSpacing: 0.01\nregions:\n"
                      "  - {name: disc, kind: wall, polygon: {points: [" +
                      points + "]}}\n  - {name: water, box: {min: [0, 0], max: [1, 1]}}\n");
    const double area = 0.5 * n * 0.04 * std::sin(2.0 * std::numbers::pi / n);
    EXPECT_LT(std::abs(g.regions[0].count * 1e-4 / area - 1.0), 0.01);
    EXPECT_NEAR(*g.regions[0].shapeVolume / area, 1.0, 1e-5); // its points have 6 decimals
    const double angle = worstNormalAngle(g, [](const Eigen::Vector3d& x) {
        return Eigen::Vector3d(x - Eigen::Vector3d(0.5, 0.5, 0));
    });
    EXPECT_LT(angle, 45.0); // the deepest sites' nearest edge is a facet of the 64-gon
}

TEST(Geometry, AnOpenPolylineLaysItsLayersOnTheSideNamed) {
    GeometryCase c("polyline");
    // A slope from (0, 0) to (2, 1): 3 layers under it (its right, travelling up the slope).
    const auto g =
        c.generate<2>("dimensions: 2\nparticleSpacing: 0.02\nregions:\n"
                      "  - {name: beach, kind: wall, polygon: {points: [[0, 0], [2, 1]], "
                      "open: true, layers: 3, side: right}}\n");
    const Eigen::Vector3d along = Eigen::Vector3d(2, 1, 0).normalized();
    const Eigen::Vector3d up(-along.y(), along.x(), 0.0);
    for (std::size_t i = 0; i < g.particles.size(); ++i) {
        Eigen::Vector3d x = Eigen::Vector3d::Zero();
        x.head<2>() = g.particles.position[i];
        const double s = x.dot(along);
        if (s > 0.0 && s < std::sqrt(5.0)) {
            EXPECT_LE(x.dot(up), 1e-12) << "a site above the slope";
            EXPECT_GT(x.dot(up), -0.06 - 1e-12) << "a site deeper than 3 layers";
            EXPECT_LT((g.normal[i] - up).norm(), 1e-6) << "the normal is the slope's, upward";
        }
    }
    // The band under the slope and, past each end, a half disc of radius 3 dx on the right.
    const double expected =
        (std::sqrt(5.0) * 0.06 + std::numbers::pi * 0.06 * 0.06) / (0.02 * 0.02);
    std::printf("polyline: %zu wall particles, %.1f for its band and end half-discs\n",
                g.particles.size(), expected);
    EXPECT_LT(std::abs(g.particles.size() / expected - 1.0), 0.03);
}

TEST(Geometry, TransformsAreExactToRoundOff) {
    GeometryCase c("transforms");
    const auto dict = core::Dictionary::fromString(
        "scale: 0.001\nrotate: {axis: [1, 2, 3], angle: 37, origin: [0.1, 0.2, 0.3]}\n"
        "translate: [0.5, -0.25, 1]\n",
        "system/particleDict");
    const auto p = generation::Placement::fromRegion(dict, 3);
    const Eigen::Vector3d x(123.0, -45.0, 678.0);
    EXPECT_LT((p.inverse(p.apply(x)) - x).norm(), 1e-12 * x.norm());
    EXPECT_LT(std::abs((p.rotation.transpose() * p.rotation - Eigen::Matrix3d::Identity()).norm()),
              1e-15);
    // A file in millimetres with scale 0.001 fills the sites of the file in metres.
    c.write("m.stl", sphere(0.05, {0.1, 0.1, 0.1}, 48));
    vtkNew<vtkSphereSource> mm;
    mm->SetRadius(50.0);
    mm->SetCenter(100.0, 100.0, 100.0);
    mm->SetThetaResolution(48);
    mm->SetPhiResolution(48);
    mm->Update();
    c.write("mm.stl", mm->GetOutput());
    const auto metres = c.generate<3>(fill("m.stl", 0.01));
    const auto millimetres = c.generate<3>(fill("mm.stl", 0.01, "    scale: 0.001\n"));
    EXPECT_EQ(metres.particles.size(), millimetres.particles.size());
    // A quarter turn of an L-shaped polygon about a point fills the sites of the turned one.
    const auto a = c.generate<2>("dimensions: 2\nparticleSpacing: 0.01\nregions:\n"
                                 "  - {name: l, polygon: {points: [[0, 0], [0.3, 0], [0.3, 0.1], "
                                 "[0.1, 0.1], [0.1, 0.2], [0, 0.2]]}, rotate: {angle: 90, origin: "
                                 "[0.5, 0.5]}, translate: [0.02, 0]}\n");
    // By hand: (x, y) -> (0.5 - (y - 0.5), 0.5 + (x - 0.5)) + (0.02, 0) = (1.02 - y, x).
    const auto b = c.generate<2>("dimensions: 2\nparticleSpacing: 0.01\nregions:\n"
                                 "  - {name: l, polygon: {points: [[1.02, 0], [1.02, 0.3], [0.92, "
                                 "0.3], [0.92, 0.1], [0.82, 0.1], [0.82, 0]]}}\n");
    ASSERT_EQ(a.particles.size(), b.particles.size());
    for (std::size_t i = 0; i < a.particles.size(); ++i) {
        EXPECT_EQ(a.particles.position[i], b.particles.position[i]);
    }
}

TEST(Geometry, SubtractCarvesTheNamedRegionsShape) {
    GeometryCase c("subtract");
    c.write("ball.stl", sphere(0.1, {0.25, 0.25, 0.25}, 64));
    const auto whole =
        c.generate<3>("dimensions: 3\nparticleSpacing: 0.01\nregions:\n"
                      "  - {name: water, box: {min: [0, 0, 0], max: [0.5, 0.5, 0.5]}}\n");
    const auto ball = c.generate<3>(fill("ball.stl", 0.01));
    const auto carved = c.generate<3>(
        "dimensions: 3\nparticleSpacing: 0.01\nregions:\n"
        "  - {name: water, box: {min: [0, 0, 0], max: [0.5, 0.5, 0.5]}, subtract: [hole]}\n"
        "  - {name: hole, kind: void, surface: {file: ball.stl}}\n");
    EXPECT_EQ(carved.particles.size(), whole.particles.size() - ball.particles.size());
    // The first region that claims a site keeps it: the same hole, the other way.
    const auto first =
        c.generate<3>("dimensions: 3\nparticleSpacing: 0.01\nregions:\n"
                      "  - {name: obstacle, kind: wall, surface: {file: ball.stl}}\n"
                      "  - {name: water, box: {min: [0, 0, 0], max: [0.5, 0.5, 0.5]}}\n");
    EXPECT_EQ(first.regions[1].count, carved.particles.size());
    EXPECT_EQ(first.regions[0].count, ball.particles.size());
    // A wall carved by a sphere has normals into the hole, towards its centre.
    const auto shell = c.generate<3>(
        "dimensions: 3\nparticleSpacing: 0.01\nregions:\n"
        "  - {name: block, kind: wall, box: {min: [0.1, 0.1, 0.1], max: [0.4, 0.4, 0.4]}, "
        "subtract: [hole]}\n"
        "  - {name: hole, kind: void, surface: {file: ball.stl}}\n");
    std::size_t towardsHole = 0;
    std::size_t nearHole = 0;
    for (std::size_t i = 0; i < shell.particles.size(); ++i) {
        const Eigen::Vector3d x = shell.particles.position[i];
        const Eigen::Vector3d toCentre = Eigen::Vector3d(0.25, 0.25, 0.25) - x;
        if (toCentre.norm() < 0.11) {
            ++nearHole;
            towardsHole += shell.normal[i].dot(toCentre.normalized()) > 0.99 ? 1 : 0;
        }
    }
    EXPECT_GT(nearHole, 100u);
    EXPECT_EQ(towardsHole, nearHole);
}

TEST(Geometry, BadGeometryIsAnErrorNamingTheFileTheRegionAndTheLine) {
    GeometryCase c("bad");
    // An open surface: a sphere with a cap cut off.
    vtkNew<vtkSphereSource> cap;
    cap->SetRadius(0.1);
    cap->SetEndPhi(150.0);
    cap->Update();
    c.write("open.stl", cap->GetOutput());
    std::ofstream(c.geometry("junk.stl")) << "solid x\n  facet normal 0 0 1\n what is this\n";
    std::ofstream(c.geometry("junk.ply")) << "\x01\x02 binary junk";
    {
        // A fuzzSurface finding: bytes that are neither text nor a whole binary STL, whose
        // bytes 80 to 83 read as a count of 2^31 triangles; VTK allocated 19 GB for them.
        std::string huge(80, 'x');
        huge[7] = '\xff';
        huge += std::string("\xff\xff\xff\x7f", 4) + std::string(100, '\0');
        std::ofstream(c.geometry("huge.stl"), std::ios::binary) << huge;
    }
    const struct {
        std::string yaml;
        std::string expected;
    } cases[] = {
        {fill("open.stl", 0.01), "open.stl is not a closed surface"},
        {fill("open.stl", 0.01), "boundary edges"},
        {fill("missing.stl", 0.01), "the surface file 'missing.stl' does not exist"},
        {fill("junk.ply", 0.01), "junk.ply does not read as a ply surface"},
        {fill("shape.step", 0.01), "expected a surface file ending .stl, .obj, .ply, .vtp or .vtk"},
        {fill("huge.stl", 0.01), "huge.stl does not read as a stl surface: it is neither binary "
                                 "STL (84 + 50 bytes a triangle: 184 bytes is no whole count)"},
        {fill("missing.stl", 0.01), "region 'body'"},
        {fill("open.stl", 0.01), "system/particleDict:6: key 'regions[0].surface.file'"},
        {"dimensions: 2\nparticleSpacing: 0.01\nregions:\n  - {name: p, polygon: {points: [[0, 0], "
         "[1, 0]]}}\n",
         "expected at least 3 points for a polygon, found 2"},
        {"dimensions: 2\nparticleSpacing: 0.01\nregions:\n  - {name: p, polygon: {points: [[0, 0], "
         "[1, 0]], open: true, fill: inside}}\n",
         "an open polyline has no inside"},
        {"dimensions: 3\nparticleSpacing: 0.01\nregions:\n  - {name: w, box: {min: [0, 0, 0], max: "
         "[1, 1, 1]}, subtract: [nothing]}\n",
         "found 'nothing'"},
        {"dimensions: 2\nparticleSpacing: 0.01\nregions:\n  - {name: w, box: {min: [0, 0], max: "
         "[1, 1]}, rotate: {axis: [0, 0, 1], angle: 3}}\n",
         "a 2D case rotates about z"},
        {"dimensions: 3\nparticleSpacing: 0.01\nregions:\n  - {name: w, box: {min: [0, 0, 0], max: "
         "[1, 1, 1]}}\n  - {name: w, box: {min: [2, 0, 0], max: [3, 1, 1]}}\n",
         "found 'w' again"},
    };
    for (const auto& k : cases) {
        const std::string message =
            k.yaml.find("dimensions: 2") == 0 ? c.errorOf<2>(k.yaml) : c.errorOf<3>(k.yaml);
        EXPECT_NE(message.find(k.expected), std::string::npos)
            << "expected '" << k.expected << "' in: " << message;
    }
    EXPECT_NE(c.errorOf<3>(fill("junk.stl", 0.01)), "no error");
}
