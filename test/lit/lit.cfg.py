# lit configuration of the ILK regression tests.
import os
import shutil

import lit.formats

config.name = "ILK"
config.test_format = lit.formats.ShTest(execute_external=False)
config.suffixes = [".dproto", ".ilk", ".test", ".kindsl", ".dtdsl", ".yaml", ".urdf", ".xml"]
config.test_source_root = os.path.dirname(__file__)
config.test_exec_root = os.path.join(config.ilk_obj_root, "test", "lit")
# test/lit/.lit_test_times.txt (committed; lit reads it from the source tree
# when the build tree has none) makes a fresh run start the slowest tests
# first, so the package builds overlap the rest. Refresh it from
# build/<dir>/test/lit/.lit_test_times.txt after adding slow tests.
config.excludes = ["Inputs", "helpers", "CMakeLists.txt", "lit.cfg.py",
                   "lit.site.cfg.py.in"]

config.environment["PATH"] = os.pathsep.join(
    [config.ilk_tools_dir, config.llvm_tools_dir,
     config.environment.get("PATH", "")])
# Sanitizer runs must fail on any report.
config.environment["ASAN_OPTIONS"] = "detect_leaks=1:abort_on_error=0"
config.environment["UBSAN_OPTIONS"] = "print_stacktrace=1:halt_on_error=1"

# Third-party data lives outside the repository (../shared/data); tests that
# read it say `REQUIRES: shared-data`.
config.substitutions.append(("%shared", config.shared_data_dir))
config.substitutions.append(
    ("%numcheck", "python3 " + os.path.join(config.ilk_src_root, "test", "lit",
                                            "helpers", "numcheck.py")))
config.substitutions.append(("%src", config.ilk_src_root))
config.substitutions.append(
    ("%chainmodel", "python3 " + os.path.join(config.ilk_src_root, "test", "lit",
                                              "helpers", "chain-model.py")))
# Compiling generated code: %cxx (the compiler ILK is built with) and
# %clangxx, with the runtime and Eigen on the include path.
gen_flags = ("-std=c++14 -Wall -Wextra -pedantic -Werror -I%s -I%s" %
             (os.path.join(config.ilk_src_root, "runtime", "include"),
              config.eigen_include))
config.substitutions.append(("%cxxgen", config.cxx_compiler + " " + gen_flags))
config.substitutions.append(("%clangxxgen", "clang++-14 " + gen_flags))
# Compiling generated C99 (docs/C99.md): %ccgen (gcc) and %clanggen with
# the strict warnings, -std left to the test; %misra is cppcheck's MISRA
# C:2012 addon; %checkc99 compares a C99 package with the Eigen one.
c_strict = ("-pedantic -Wall -Wextra -Wconversion -Wshadow -Wcast-qual "
            "-Wstrict-prototypes -Wvla -Werror")
config.substitutions.append(("%ccgen", "gcc " + c_strict))
config.substitutions.append(("%clanggen", "clang-14 " + c_strict))
config.substitutions.append(("%misra", "cppcheck --addon=misra --std=c99 -q"))
config.substitutions.append(
    ("%checkc99", "python3 %s --runtime-include %s --eigen-include %s --src %s"
     % (os.path.join(config.ilk_src_root, "test", "lit", "helpers", "check-c99.py"),
        os.path.join(config.ilk_src_root, "runtime", "include"),
        config.eigen_include, config.ilk_src_root)))
# %checkclosedform checks a closed-form IK solver through its C99 package.
config.substitutions.append(
    ("%checkclosedform", "python3 " + os.path.join(
        config.ilk_src_root, "test", "lit", "helpers", "check-closed-form.py")))
# %checktaste builds and checks the TASTE block of ilkc --taste.
config.substitutions.append(
    ("%checktaste", "python3 %s --src %s --runtime-cmake %s --cmake %s --ilkc ilkc"
     % (os.path.join(config.ilk_src_root, "test", "lit", "helpers", "check-taste.py"),
        config.ilk_src_root, os.path.join(config.ilk_src_root, "runtime", "cmake"),
        config.cmake)))
# After the longer names it is a prefix of.
config.substitutions.append(("%cxx", config.cxx_compiler))
config.substitutions.append(("%cmake", config.cmake))
config.substitutions.append(
    ("%checkpkg", "python3 " + os.path.join(config.ilk_src_root, "test", "lit",
                                            "helpers", "check-package.py")))
if config.sanitize:
    config.environment["ILK_PACKAGE_CXXFLAGS"] = \
        "-fsanitize=address,undefined -fno-sanitize-recover=undefined"
if os.path.isdir(config.shared_data_dir):
    config.available_features.add("shared-data")
if config.sanitize:
    config.available_features.add("sanitize")
# The Octave back end's tests run its code where GNU Octave is installed
# (scripts/test.sh installs it; test/python/test_octave_target.py checks the
# numbers).
if shutil.which("octave-cli"):
    config.available_features.add("octave")
# Tests that run code compiled with -mfma need a CPU that has it.
try:
    with open("/proc/cpuinfo") as f:
        if " fma " in f.read():
            config.available_features.add("fma")
except OSError:
    pass
