// OpenGL declarations for the render layer. The layer links no GL library: the executable
// provides the functions (libOSMesa for headless runs, libGL with GLFW for the window), and
// both export every entry point up to GL 4.5, so prototypes are used directly.
#pragma once
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
