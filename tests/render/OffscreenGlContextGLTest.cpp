// The offscreen context is OpenGL 4.5 core and reports the limits the renderer sizes itself by.
#include <QGuiApplication>
#include <QtTest>

#include "render/OffscreenGlContext.h"

using diaphane::render::OffscreenGlContext;

class OffscreenGlContextGLTest : public QObject {
  Q_OBJECT
 private slots:
  void createsA45CoreContextWithLimits() {
    OffscreenGlContext context;
    if (!context.isValid())
      QSKIP(qPrintable(QString::fromStdString("no GL 4.5: " + context.error())));
    const auto limits = context.limits();
    QVERIFY2(!limits.renderer.empty(), "no GL_RENDERER string");
    QVERIFY2(limits.max3dTextureSize >= 256, "GL_MAX_3D_TEXTURE_SIZE below the GL 4.5 minimum");
    // GL 4.5 guarantees at least 2^27 bytes per shader storage block and 8 bindings.
    QVERIFY(limits.maxShaderStorageBlockSize >= (std::int64_t{1} << 27));
    QVERIFY(limits.maxShaderStorageBufferBindings >= 8);
    qInfo("GL: %s | %s | 3D %d | SSBO block %lld", limits.renderer.c_str(), limits.version.c_str(),
          limits.max3dTextureSize, static_cast<long long>(limits.maxShaderStorageBlockSize));
  }
};

QTEST_MAIN(OffscreenGlContextGLTest)
#include "OffscreenGlContextGLTest.moc"
