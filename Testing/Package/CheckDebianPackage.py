# The Debian package: cpack builds it from the build tree, and it holds the
# plugin, the library, the headers, the CMake package, the Python package and
# the licence under /usr, nothing else, and depends on the ParaView release
# the build used (and what the binaries link).
#   python3 CheckDebianPackage.py CPACK BUILD_DIR OUT_DIR VERSION PARAVIEW_VERSION
import glob
import os
import shutil
import subprocess
import sys

cpack, build, out, version, paraview = sys.argv[1:6]
failures = []


def expect(ok, what):
    if not ok:
        failures.append(what)
        print("FAILED:", what)


shutil.rmtree(out, ignore_errors=True)
made = subprocess.run([cpack, "-G", "DEB", "--config", os.path.join(build, "CPackConfig.cmake"), "-B", out],
                      capture_output=True, text=True)
print(made.stdout[-2000:], made.stderr[-2000:])
debs = glob.glob(os.path.join(out, "isometricmorph_*.deb"))
if made.returncode != 0 or len(debs) != 1:
    print("FAILED: cpack made %s (exit %d)" % (debs, made.returncode))
    sys.exit(1)
deb = debs[0]
arch = subprocess.run(["dpkg", "--print-architecture"], capture_output=True, text=True).stdout.strip()
expect(os.path.basename(deb) == "isometricmorph_%s_%s.deb" % (version, arch), "package file name %s" % deb)


def field(name):
    return subprocess.run(["dpkg-deb", "-f", deb, name], capture_output=True, text=True).stdout.strip()


listing = subprocess.run(["dpkg-deb", "-c", deb], capture_output=True, text=True, check=True).stdout
# "mode owner size date time ./path", and " -> target" after a link's path.
files = {line.split()[5].lstrip(".") for line in listing.splitlines() if not line.startswith("d")}
release = ".".join(paraview.split(".")[:2])
for wanted in ["/usr/lib/paraview-%s/plugins/IsometricMorph/IsometricMorph.so" % release,
               "/usr/lib/libIsometricMorphFilters.so.%s" % version,
               "/usr/lib/libIsometricMorphFilters.so",
               "/usr/include/IsometricMorph/vtkIsometricMorph.h",
               "/usr/include/IsometricMorph/vtkIsometricTemporalInterpolator.h",
               "/usr/include/IsometricMorph/vtkBVHReader.h",
               "/usr/include/IsometricMorph/vtkIsometricMorphVersion.h",
               "/usr/lib/cmake/IsometricMorph/IsometricMorphConfig.cmake",
               "/usr/lib/cmake/IsometricMorph/IsometricMorphConfigVersion.cmake",
               "/usr/lib/cmake/IsometricMorph/IsometricMorph-targets.cmake",
               "/usr/lib/python3/dist-packages/isometricmorph/__init__.py",
               "/usr/lib/python3/dist-packages/isometricmorph/arrays.py",
               "/usr/lib/python3/dist-packages/isometricmorph/_layout.py",
               "/usr/lib/python3/dist-packages/isometricmorph/__main__.py",
               "/usr/lib/python3/dist-packages/isometricmorph/IsometricMorphFilters.so",
               "/usr/share/doc/isometricmorph/copyright"]:
    expect(wanted in files, "the package holds %s" % wanted)
strays = sorted(f for f in files if not f.startswith("/usr/") or "Testing" in f or "/bin/" in f)
expect(not strays, "nothing outside /usr, no tests or programs: %s" % strays[:5])

depends = field("Depends")
print("Depends:", depends)
entries = {d.strip() for d in depends.split(",")}
major, minor = paraview.split(".")[:2]
for package in ["paraview", "python3-paraview"]:
    for bound in ["(>= %s)" % paraview, "(<< %s.%d~)" % (major, int(minor) + 1)]:
        expect("%s %s" % (package, bound) in entries, "Depends has %s %s" % (package, bound))
expect("python3-numpy" in entries, "Depends has python3-numpy")
expect(any(d.startswith("libcholmod") for d in entries), "Depends has CHOLMOD's library (dpkg-shlibdeps)")
# CHOLMOD's factorisation is 1.7 times slower on Debian's fallback BLAS.
expect(field("Recommends") == "libopenblas0", "Recommends is libopenblas0, got %r" % field("Recommends"))
expect(field("Package") == "isometricmorph" and field("Version") == version,
       "Package %s, Version %s" % (field("Package"), field("Version")))

if failures:
    sys.exit(1)
print("package %s: %d files, Depends: %s" % (os.path.basename(deb), len(files), depends))
