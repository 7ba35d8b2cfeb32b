# SPDX-License-Identifier: Apache-2.0
sluice_unit_test(models test_WallMotion.cpp test_AdamiWall.cpp test_SunParticleShifting.cpp
                 test_MorrisViscosity.cpp test_ViscosityModels.cpp
                 test_TaitEquationOfState.cpp test_MonaghanTensileCorrection.cpp)
