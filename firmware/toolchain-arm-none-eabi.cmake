# CMake toolchain file for the firmware cross-build (Debian's gcc-arm-none-eabi): bare-metal ARM,
# no operating system. Used only by the `firmware` target (firmware/cross/), never by the host build.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

find_program(ARM_NONE_EABI_GXX arm-none-eabi-g++)
if(NOT ARM_NONE_EABI_GXX)
  message(FATAL_ERROR "arm-none-eabi-g++ not found: install the cross toolchain with "
                      "'scripts/install-deps.sh firmware' (Debian: gcc-arm-none-eabi libnewlib-arm-none-eabi "
                      "libstdc++-arm-none-eabi-newlib)")
endif()
get_filename_component(ARM_NONE_EABI_BIN ${ARM_NONE_EABI_GXX} DIRECTORY)

set(CMAKE_C_COMPILER ${ARM_NONE_EABI_BIN}/arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER ${ARM_NONE_EABI_BIN}/arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER ${ARM_NONE_EABI_BIN}/arm-none-eabi-gcc)
set(ARM_NONE_EABI_SIZE ${ARM_NONE_EABI_BIN}/arm-none-eabi-size)
set(ARM_NONE_EABI_NM ${ARM_NONE_EABI_BIN}/arm-none-eabi-nm)
set(ARM_NONE_EABI_OBJDUMP ${ARM_NONE_EABI_BIN}/arm-none-eabi-objdump)
set(ARM_NONE_EABI_CXXFILT ${ARM_NONE_EABI_BIN}/arm-none-eabi-c++filt)

# The compiler checks cannot link a program without a board's start-up code.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
