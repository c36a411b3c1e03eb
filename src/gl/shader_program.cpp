#include "gl/shader_program.h"

#include "gl/gl_loader.h"
#include "gl/shader_sources.h"

#include <vector>

namespace vfc {
namespace {

std::string infoLog(GLuint object, bool program) {
    GLint length = 0;
    program ? glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length) : glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<size_t>(length > 1 ? length : 1));
    program ? glGetProgramInfoLog(object, length, nullptr, log.data())
            : glGetShaderInfoLog(object, length, nullptr, log.data());
    std::string s(log.data());
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
    for (char& c : s)
        if (c == '\n') c = ' ';  // one-line errors
    return s;
}

GLuint compile(GLenum stage, std::string_view file, std::string_view versionLine, std::string& error) {
    const std::string_view embedded = embeddedShader(file);
    if (embedded.empty()) {
        error = "shader " + std::string(file) + " is not embedded in this build";
        return 0;
    }
    std::string source(embedded);
    if (!versionLine.empty()) {
        // The variant's #version (and defines) in place of the file's first line, so line numbers
        // in the driver's log still match the file.
        const size_t eol = source.find('\n');
        source.replace(0, eol, versionLine);
    }
    const GLuint shader = glCreateShader(stage);
    const char* text = source.data();
    const GLint length = static_cast<GLint>(source.size());
    glShaderSource(shader, 1, &text, &length);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        error = "shaders/" + std::string(file) + ": " + infoLog(shader, false);
        glDeleteShader(shader);
        return 0;
    }
    return shader;
}

}  // namespace

ShaderProgram::~ShaderProgram() {
    if (program_) glDeleteProgram(program_);
}

bool ShaderProgram::build(std::string_view vertexFile, std::string_view fragmentFile, std::string& error,
                          std::string_view vertexVersionLine, std::string_view fragmentVersionLine) {
    const GLuint vs = compile(GL_VERTEX_SHADER, vertexFile, vertexVersionLine, error);
    if (!vs) return false;
    const GLuint fs = compile(GL_FRAGMENT_SHADER, fragmentFile, fragmentVersionLine, error);
    if (!fs) {
        glDeleteShader(vs);
        return false;
    }
    return link({vs, fs}, std::string(vertexFile) + " + " + std::string(fragmentFile), error);
}

bool ShaderProgram::buildCompute(std::string_view computeFile, std::string& error) {
    const GLuint cs = compile(GL_COMPUTE_SHADER, computeFile, {}, error);
    return cs && link({cs}, std::string(computeFile), error);
}

bool ShaderProgram::link(std::initializer_list<uint32_t> shaders, const std::string& what, std::string& error) {
    const GLuint program = glCreateProgram();
    for (GLuint s : shaders) glAttachShader(program, s);
    glLinkProgram(program);
    for (GLuint s : shaders) glDeleteShader(s);
    GLint ok = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
        error = "linking shaders/" + what + ": " + infoLog(program, true);
        glDeleteProgram(program);
        return false;
    }
    if (program_) glDeleteProgram(program_);
    program_ = program;
    return true;
}

void ShaderProgram::use() const { glUseProgram(program_); }

int32_t ShaderProgram::uniform(const char* name) const { return glGetUniformLocation(program_, name); }

}  // namespace vfc
