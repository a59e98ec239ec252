"""The one compiled part of harvestbench: the C block kernel of sphere-model robots
(`harvestbench/collision/_rake.c` with `_rake_body.h`, a shared library without Python API that numba
code calls).
Optional: an install without a C compiler still works, and the numba block kernel serves instead
(the same verdicts). Everything else is configured in pyproject.toml."""

from setuptools import Extension, setup

setup(ext_modules=[Extension("harvestbench.collision._rake_c", sources=["harvestbench/collision/_rake.c"],
                             extra_compile_args=["-O3", "-std=c99", "-ffp-contract=off", "-fno-math-errno", "-Wno-psabi"],
                             depends=["harvestbench/collision/_rake_body.h"],
                             libraries=["m"], optional=True)])
