dnl configure.ac - libtrim, its tools, and the Trim domain editor.
AC_PREREQ([2.69])

m4_define([trim_major_version], [0])
m4_define([trim_minor_version], [1])
m4_define([trim_micro_version], [0])
m4_define([trim_version],
          [trim_major_version.trim_minor_version.trim_micro_version])

AC_INIT([trim], [trim_version], [https://example.invalid/trim/issues], [trim])
AC_CONFIG_SRCDIR([src/trim/trim.h])
AC_CONFIG_AUX_DIR([build-aux])
AC_CONFIG_MACRO_DIR([m4])
AC_CONFIG_HEADERS([config.h])
AC_REQUIRE_AUX_FILE([tap-driver.sh])

AM_INIT_AUTOMAKE([1.14 foreign subdir-objects tar-ustar dist-xz no-dist-gzip
                  -Wall -Wno-portability parallel-tests])
AM_SILENT_RULES([yes])
AC_USE_SYSTEM_EXTENSIONS

AC_PROG_CC
dnl C++ only for tests/bench/bench-occt (OpenCASCADE); before LT_INIT so
dnl libtool can link C++ programs.
AC_PROG_CXX
AM_PROG_AR
LT_INIT([disable-static])
LT_LIB_M
PKG_PROG_PKG_CONFIG

TRIM_MAJOR_VERSION=trim_major_version
TRIM_MINOR_VERSION=trim_minor_version
TRIM_MICRO_VERSION=trim_micro_version
AC_SUBST([TRIM_MAJOR_VERSION])
AC_SUBST([TRIM_MINOR_VERSION])
AC_SUBST([TRIM_MICRO_VERSION])

dnl Libtool version of libtrim, C:R:A.  Rules, for each release:
dnl - the source changed at all: R++;
dnl - interfaces were added, removed or changed: C++, R = 0;
dnl - interfaces were added: A++;
dnl - interfaces were removed or changed: A = 0.
LIBTRIM_LT_VERSION=0:0:0
AC_SUBST([LIBTRIM_LT_VERSION])

dnl ------------------------------------------------------------------
dnl Threads (the editor tessellates off the main thread; the renderer
dnl uses both cores)
dnl ------------------------------------------------------------------
AC_SUBST([PTHREAD_LIBS], ["-pthread"])
AC_SUBST([PTHREAD_CFLAGS], ["-pthread"])

dnl ------------------------------------------------------------------
dnl Dependencies
dnl ------------------------------------------------------------------
PKG_CHECK_MODULES([X11], [x11 xext])
PKG_CHECK_MODULES([PNG], [libpng])
PKG_CHECK_MODULES([GLIB], [glib-2.0 >= 2.56])

AC_ARG_ENABLE([editor],
  [AS_HELP_STRING([--disable-editor], [do not build the GTK 3 domain editor])],
  [], [enable_editor=yes])
AS_IF([test "x$enable_editor" = xyes],
  [PKG_CHECK_MODULES([GTK], [gtk+-3.0 >= 3.22 cairo cairo-svg cairo-pdf gio-2.0 gmodule-export-2.0])
   GLIB_COMPILE_RESOURCES=`$PKG_CONFIG --variable glib_compile_resources gio-2.0`
   AC_SUBST([GLIB_COMPILE_RESOURCES])
   GLIB_GSETTINGS])
AM_CONDITIONAL([BUILD_EDITOR], [test "x$enable_editor" = xyes])

dnl Benchmark baselines: GLU's NURBS tessellator and Mesa's llvmpipe via
dnl OSMesa.  Only `make bench` uses them; the library never does.
PKG_CHECK_MODULES([GLU], [glu gl], [have_glu=yes], [have_glu=no])
PKG_CHECK_MODULES([OSMESA], [osmesa], [have_osmesa=yes], [have_osmesa=no])
AM_CONDITIONAL([HAVE_GLU], [test "x$have_glu" = xyes])
AM_CONDITIONAL([HAVE_OSMESA], [test "x$have_osmesa" = xyes])

dnl OpenCASCADE's BRepMesh, for bench-occt (C++).  Debian:
dnl libocct-{foundation,modeling-data,modeling-algorithms}-dev, and
dnl libocct-visualization-dev for NCollection_AliasedArray.hxx, which
dnl Poly_Triangulation.hxx includes.  OCCT_CFLAGS / OCCT_LIBS override.
AC_ARG_VAR([OCCT_CFLAGS], [C++ flags for OpenCASCADE (bench-occt only)])
AC_ARG_VAR([OCCT_LIBS], [linker flags for OpenCASCADE (bench-occt only)])
AS_IF([test "x$OCCT_CFLAGS" = x],
  [OCCT_CFLAGS="-isystem /usr/include/opencascade"])
AS_IF([test "x$OCCT_LIBS" = x],
  [OCCT_LIBS="-lTKMesh -lTKTopAlgo -lTKGeomAlgo -lTKBRep -lTKGeomBase -lTKG3d -lTKG2d -lTKMath -lTKernel"])
have_occt=no
AC_LANG_PUSH([C++])
trim_save_CPPFLAGS=$CPPFLAGS
trim_save_LIBS=$LIBS
CPPFLAGS="$CPPFLAGS $OCCT_CFLAGS"
LIBS="$OCCT_LIBS $LIBS"
AC_CHECK_HEADER([BRepMesh_IncrementalMesh.hxx],
  [AC_MSG_CHECKING([for OpenCASCADE BRepMesh and Poly_Triangulation])
   AC_LINK_IFELSE([AC_LANG_PROGRAM([[#include <BRepMesh_IncrementalMesh.hxx>
#include <Poly_Triangulation.hxx>]],
       [[BRepMesh_IncrementalMesh m; Poly_Triangulation t;]])],
     [have_occt=yes])
   AC_MSG_RESULT([$have_occt])])
CPPFLAGS=$trim_save_CPPFLAGS
LIBS=$trim_save_LIBS
AC_LANG_POP([C++])
AM_CONDITIONAL([HAVE_OCCT], [test "x$have_occt" = xyes])

dnl X server for the GUI and X11 tests.
AC_PATH_PROG([XVFB], [Xvfb], [no])
AM_CONDITIONAL([HAVE_XVFB], [test "x$XVFB" != xno])

AM_GNU_GETTEXT_VERSION([0.21])
AM_GNU_GETTEXT([external])
GETTEXT_PACKAGE=trim
AC_SUBST([GETTEXT_PACKAGE])
AC_DEFINE_UNQUOTED([GETTEXT_PACKAGE], ["$GETTEXT_PACKAGE"], [gettext domain])

dnl ------------------------------------------------------------------
dnl Build flavours
dnl ------------------------------------------------------------------
AC_ARG_ENABLE([debug],
  [AS_HELP_STRING([--enable-debug=@<:@yes/minimum/no@:>@],
                  [assertions and checks: yes (all, plus internal mesh checks),
                   minimum (assert only, the default), no (NDEBUG)])],
  [], [enable_debug=minimum])
AS_CASE([$enable_debug],
  [yes], [DEBUG_CFLAGS="-DTRIM_ENABLE_CHECKS=1 -g"],
  [minimum], [DEBUG_CFLAGS=""],
  [no], [DEBUG_CFLAGS="-DNDEBUG"],
  [AC_MSG_ERROR([unknown --enable-debug value: $enable_debug])])
AC_SUBST([DEBUG_CFLAGS])

TRIM_WARN_CFLAGS="-Wall -Wextra -Wshadow -Wundef -Wwrite-strings \
-Wredundant-decls -Wdouble-promotion -Wmissing-declarations \
-Wmissing-prototypes -Wstrict-prototypes -Wold-style-definition \
-Wpointer-arith -Wformat=2 -Wvla -Wno-unused-parameter"
AC_ARG_ENABLE([werror],
  [AS_HELP_STRING([--enable-werror], [treat compiler warnings as errors])],
  [], [enable_werror=no])
AS_IF([test "x$enable_werror" = xyes],
  [TRIM_WARN_CFLAGS="$TRIM_WARN_CFLAGS -Werror"])
AC_SUBST([TRIM_WARN_CFLAGS])

AC_ARG_ENABLE([sanitizers],
  [AS_HELP_STRING([--enable-sanitizers],
                  [build with -fsanitize=address,undefined,float-cast-overflow])],
  [], [enable_sanitizers=no])
AS_IF([test "x$enable_sanitizers" = xyes],
  [SANITIZER_FLAGS="-fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all -fno-omit-frame-pointer"],
  [SANITIZER_FLAGS=""])
AC_SUBST([SANITIZER_FLAGS])
AM_CONDITIONAL([SANITIZERS], [test "x$enable_sanitizers" = xyes])

AC_CONFIG_FILES([
  Makefile
  po/Makefile.in
  src/trim/trim-version.h
  trim.pc
])
AC_OUTPUT

echo "
  trim $VERSION

    compiler:          $CC
    debug:             $enable_debug
    warnings as errors: $enable_werror
    sanitizers:        $enable_sanitizers
    editor (GTK 3):    $enable_editor
    bench vs GLU:      $have_glu
    bench vs OSMesa:   $have_osmesa
    bench vs OCCT:     $have_occt
    Xvfb for tests:    $XVFB
"
