# Package tests (label `package`): swarmbot as its users get it.
#   package.install           cmake --install of this build into a fresh prefix (fixture)
#   package.find_package      consumer with find_package(swarmbot CONFIG) on that prefix
#   package.find_package_32bit the same consumer cross-built for 32-bit ARM: the version file
#                             must accept a 32-bit consumer (ARCH_INDEPENDENT)
#   package.pkg_config        consumer compiled with `pkg-config --cflags swarmbot`
#   package.add_subdirectory  consumer that adds the source tree
# Consumers compile with -fno-exceptions -fno-rtti -Werror, as firmware does.
set(work "${CMAKE_CURRENT_BINARY_DIR}")
set(prefix "${work}/prefix")
set(driver ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${PROJECT_BINARY_DIR}
           -DPREFIX=${prefix} -DCXX=${CMAKE_CXX_COMPILER} -DBUILD_TYPE=${CMAKE_BUILD_TYPE})
set(script "${CMAKE_CURRENT_SOURCE_DIR}/package_test.cmake")
set(package_tests package.add_subdirectory)

if(SWARMBOT_INSTALL)
  add_test(NAME package.install COMMAND ${driver} -DSTEP=install -P ${script})
  set_tests_properties(package.install PROPERTIES FIXTURES_SETUP swarmbot_prefix)

  add_test(NAME package.find_package
           COMMAND ${driver} -DSTEP=find_package -DWORK=${work}/find_package -P ${script})

  find_program(SWARMBOT_ARM_LINUX_CXX arm-linux-gnueabi-g++)
  find_program(SWARMBOT_QEMU_ARM qemu-arm-static)
  if(SWARMBOT_ARM_LINUX_CXX AND SWARMBOT_QEMU_ARM)
    add_test(NAME package.find_package_32bit
             COMMAND ${driver} -DSTEP=find_package -DWORK=${work}/find_package_32bit
                     -DTOOLCHAIN=${PROJECT_SOURCE_DIR}/cmake/toolchains/arm-linux-gnueabi.cmake -P ${script})
  else()
    add_test(NAME package.find_package_32bit
             COMMAND sh -c "echo 'SKIPPED: arm-linux-gnueabi-g++ or qemu-arm-static not found'; exit 77")
  endif()

  add_test(NAME package.pkg_config COMMAND ${driver} -DSTEP=pkg_config -DWORK=${work}/pkg_config -P ${script})

  set_tests_properties(package.find_package package.find_package_32bit package.pkg_config PROPERTIES
    FIXTURES_REQUIRED swarmbot_prefix)
  list(APPEND package_tests package.install package.find_package package.find_package_32bit package.pkg_config)
endif()

add_test(NAME package.add_subdirectory
         COMMAND ${driver} -DSTEP=add_subdirectory -DWORK=${work}/add_subdirectory -P ${script})

set_tests_properties(${package_tests} PROPERTIES LABELS package SKIP_RETURN_CODE 77 TIMEOUT 300)
