#!/usr/bin/env bash
# The objects compiled for a wider ISA (the registry's batch kernels batch_avx2,
# batch_avx512; codegen's joint trigonometry sincos_avx2, sincos_avx512) must
# define no symbol the linker could share with the rest of
# the program: a weak (COMDAT) inline function or template instantiated there
# carries AVX instructions, and if the linker kept that copy for every caller,
# the baseline code would fault on a CPU without AVX. Each object may define one
# global function, its entry points (batch_kernels_<level>; sincos_<level> and atan2_<level>;
# polish_<level>), which
# the program calls only on a CPU that has the level; every other
# function must be local (nm's t). Shared data (the robots' constexpr arrays,
# nm's u and V) holds the same constants whatever the ISA and is allowed.
#   isa_objects_test.sh OBJECT...   ($<TARGET_OBJECTS:kinegen_registry> and of kinegen_codegen)
set -euo pipefail
checked=0
for object in "$@"; do
  case "$(basename "$object")" in
    batch_avx2.cpp.o) allowed='batch_kernels_avx2' ;;
    batch_avx512.cpp.o) allowed='batch_kernels_avx512' ;;
    sincos_avx2.cpp.o) allowed='(sincos|atan2)_avx2' ;;
    sincos_avx512.cpp.o) allowed='(sincos|atan2)_avx512' ;;
    chain_polish_avx2.cpp.o) allowed='polish_avx2' ;;
    chain_polish_avx512.cpp.o) allowed='polish_avx512' ;;
    *) continue ;;
  esac
  checked=$((checked + 1))
  # Global or weak functions: nm's T, W and w (weak), i (indirect).
  shared=$(nm --defined-only -C "$object" | awk '$2 ~ /^[TWwi]$/ {print}' | grep -Ev "::${allowed}\(" || true)
  if [ -n "$shared" ]; then
    echo "$object defines symbols the rest of the program could bind to (built for a wider ISA):"
    echo "$shared" | head -20
    exit 1
  fi
  echo "$object: no function but ${allowed} is global"
done
if [ "$checked" -ne 6 ]; then
  echo "expected the six objects built for AVX2 and AVX-512 among the arguments, found $checked"
  exit 1
fi
