# SPDX-License-Identifier: Apache-2.0
sluice_unit_test(particles test_NeighbourSearch.cpp)
