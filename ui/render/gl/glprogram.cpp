// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/render/gl/glprogram.h"

#include <string>
#include <vector>

namespace sc {

namespace {

QString infoLog(GlFunctions &gl, GLuint object, bool program)
{
    GLint length = 0;
    if (program)
        gl.GetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
    else
        gl.GetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(std::size_t(std::max(length, 1)), '\0');
    if (program)
        gl.GetProgramInfoLog(object, GLsizei(log.size()), nullptr, log.data());
    else
        gl.GetShaderInfoLog(object, GLsizei(log.size()), nullptr, log.data());
    return QString::fromLocal8Bit(log.data()).trimmed();
}

GLuint compile(GlFunctions &gl, GLenum type, const char *source, QString *error)
{
    const GLuint shader = gl.CreateShader(type);
    gl.ShaderSource(shader, 1, &source, nullptr);
    gl.CompileShader(shader);
    GLint ok = GL_FALSE;
    gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        if (error)
            *error = QStringLiteral("%1 shader: %2")
                         .arg(type == GL_VERTEX_SHADER ? QStringLiteral("vertex")
                                                       : QStringLiteral("fragment"),
                              infoLog(gl, shader, false));
        gl.DeleteShader(shader);
        return 0;
    }
    return shader;
}

} // namespace

bool GlProgram::build(GlFunctions &gl, const char *vertex, const char *fragment, QString *error,
                      const char *defines)
{
    mGl = &gl;
    const GLuint vs = compile(gl, GL_VERTEX_SHADER, vertex, error);
    if (!vs)
        return false;
    std::string source = fragment;
    if (defines) {
        const std::size_t eol = source.find('\n');
        source.insert(eol == std::string::npos ? source.size() : eol + 1, defines);
    }
    const GLuint fs = compile(gl, GL_FRAGMENT_SHADER, source.c_str(), error);
    if (!fs) {
        gl.DeleteShader(vs);
        return false;
    }
    mId = gl.CreateProgram();
    gl.AttachShader(mId, vs);
    gl.AttachShader(mId, fs);
    gl.LinkProgram(mId);
    gl.DeleteShader(vs);
    gl.DeleteShader(fs);
    GLint ok = GL_FALSE;
    gl.GetProgramiv(mId, GL_LINK_STATUS, &ok);
    if (!ok) {
        if (error)
            *error = QStringLiteral("linking: %1").arg(infoLog(gl, mId, true));
        gl.DeleteProgram(mId);
        mId = 0;
        return false;
    }
    return true;
}

void GlProgram::release(GlFunctions &gl)
{
    if (mId)
        gl.DeleteProgram(mId);
    mId = 0;
    mUniforms.clear();
}

GLint GlProgram::uniform(const char *name)
{
    auto it = mUniforms.find(name);
    if (it == mUniforms.end())
        it = mUniforms.emplace(name, mGl ? mGl->GetUniformLocation(mId, name) : -1).first;
    return it->second;
}

} // namespace sc
