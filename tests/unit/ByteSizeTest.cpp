// Sizes in messages read in the units a person reads: bytes, KiB, ... EiB.
#include <QtTest>
#include <cstdint>
#include <limits>

#include "util/ByteSize.h"

using namespace diaphane;

class ByteSizeTest : public QObject {
  Q_OBJECT
 private slots:
  void readsInBinaryUnits_data() {
    QTest::addColumn<quint64>("bytes");
    QTest::addColumn<QString>("text");
    QTest::newRow("one") << quint64{1} << "1 byte";
    QTest::newRow("small") << quint64{512} << "512 bytes";
    QTest::newRow("one KiB") << quint64{1024} << "1 KiB";
    QTest::newRow("KiB and a half") << quint64{1536} << "1.5 KiB";
    QTest::newRow("just under a MiB") << quint64{1048575} << "1 MiB";
    QTest::newRow("budget") << (quint64{16} << 30U) << "16 GiB";
    // The pixel data of a DICOM file with absurd dimensions, as `diaphane info` reported it.
    QTest::newRow("hostile") << quint64{429483622500000} << "390.6 TiB";
    QTest::newRow("largest") << std::numeric_limits<quint64>::max() << "16 EiB";
  }
  void readsInBinaryUnits() {
    QFETCH(quint64, bytes);
    QFETCH(QString, text);
    QCOMPARE(QString::fromStdString(ByteSize::text(bytes)), text);
  }
};

QTEST_GUILESS_MAIN(ByteSizeTest)
#include "ByteSizeTest.moc"
