#!/usr/bin/env bash
# Prints the build folder of a CMake preset (CMakePresets.json): build/ for release and ci,
# build-<preset>/ for the others.
case "${1:-release}" in
  release | ci) echo build ;;
  *) echo "build-$1" ;;
esac
