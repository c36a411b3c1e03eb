#include "gl/submit_caps.h"

#include "gl/gl_loader.h"

namespace vfc {

IndirectSupport currentIndirectSupport() {
    IndirectSupport s;
    GLint major = 0, minor = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    s.glMajor = major;
    s.glMinor = minor;
    s.softwareRenderer = currentGlInfo().softwareRenderer();
    // Storage-buffer limits exist only from 4.3; asking an older context would raise an error.
    if (major > 4 || (major == 4 && minor >= 3)) {
        GLint blocks = 0;
        glGetIntegerv(GL_MAX_VERTEX_SHADER_STORAGE_BLOCKS, &blocks);
        GLint64 bytes = 0;
        glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &bytes);
        s.vertexStorageBlocks = blocks;
        s.maxStorageBlockBytes = bytes;
        GLint computeBlocks = 0, groupsX = 0;
        glGetIntegerv(GL_MAX_COMPUTE_SHADER_STORAGE_BLOCKS, &computeBlocks);
        glGetIntegeri_v(GL_MAX_COMPUTE_WORK_GROUP_COUNT, 0, &groupsX);
        s.computeStorageBlocks = computeBlocks;
        s.maxComputeGroupsX = groupsX;
    }
    return s;
}

}  // namespace vfc
