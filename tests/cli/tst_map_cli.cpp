// SPDX-License-Identifier: GPL-3.0-or-later
// `coach map` end to end (docs/formats.md, "What would the Coach pick here"): its JSON against
// `coach assess` of the moved situations, its errors, and the picture it draws.
#include "engine/io/planbasereader.h"
#include "engine/io/situationio.h"
#include "engine/selection/coachmap.h"
#include "ui/render/scene/coachmapscene.h"
#include "ui/render/scene/scenelayout.h"

#include "processrun.h"
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QSet>
#include <QTemporaryDir>

#include <QTest>

using namespace sc;
using namespace sc::test;

class TestMapCli : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase();
    void agreesWithAssess();
    void noBallCarrierIsAnError();
    void badArguments();
    void drawsTheMap();

private:
    using Run = ProcessRun;
    Run coach(const QStringList &args) const;
    static QString source(const char *relative)
    {
        return QStringLiteral(SC_SOURCE_DIR "/") + QString::fromLatin1(relative);
    }
    static QString planbase() { return source("planbases/ssl-offense.planbase.xml"); }
    static QString counterAttack()
    {
        return source("planbases/situations/counter-attack.situation.xml");
    }
    QString writeTemp(const QString &name, const QByteArray &data) const;

    QTemporaryDir mDir;
};

TestMapCli::Run TestMapCli::coach(const QStringList &args) const
{
    // No display of any kind: the map is drawn offscreen.
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    for (const char *name : {"DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM"})
        env.remove(QString::fromLatin1(name));
    return runProcess(QStringLiteral(COACH_BINARY), QStringList{QStringLiteral("map")} + args, env);
}

QString TestMapCli::writeTemp(const QString &name, const QByteArray &data) const
{
    return writeTestFile(mDir.filePath(name), data);
}

void TestMapCli::initTestCase()
{
    QVERIFY(mDir.isValid());
    QVERIFY(QFile::exists(QStringLiteral(COACH_BINARY)));
}

// A few regions of the map, each against `coach assess` of the situation
// with the carrier and the ball moved there, written to a file.
void TestMapCli::agreesWithAssess()
{
    const QString memory = writeTemp(
        QStringLiteral("m.memory.xml"),
        "<coachmemory format=\"1\"><expert name=\"standard\">"
        "<record key=\"through-ball-central\" success=\"4\" failure=\"0\"/>"
        "<record key=\"first-time-finish\" success=\"0\" failure=\"2\"/></expert>"
        "<expert name=\"pass\"><record key=\"pass\" success=\"1\" failure=\"3\"/></expert>"
        "</coachmemory>\n");
    const QStringList common{QStringLiteral("--memory"), memory, QStringLiteral("--json")};
    const Run map = coach(QStringList{planbase(), counterAttack()} + common);
    QVERIFY2(map.code == 0, map.err.constData());
    const QJsonObject o = map.json();
    QCOMPARE(o.value(QStringLiteral("ballcarrier")).toInt(), 2);
    const QJsonArray regions = o.value(QStringLiteral("regions")).toArray();
    QCOMPARE(regions.size(), 80);

    Situation s = *readSituationFile(counterAttack()).value;
    const int carrier = s.ballCarrierIndex();
    for (int region : {1, 26, 35, 45, 58, 59, 80}) {
        const QJsonObject cell = regions[region - 1].toObject();
        QCOMPARE(cell.value(QStringLiteral("region")).toInt(), region);
        Situation moved = s;
        Robot &r = moved.own[std::size_t(carrier)];
        r.position = Field().regionCenter(region);
        r.givenRegion = 0;
        moved.ball = r.position;
        moved.ballCarrierId = r.id;
        const QString file =
            writeTemp(QStringLiteral("moved%1.situation.xml").arg(region), writeSituation(moved));
        QProcess p;
        p.start(QStringLiteral(COACH_BINARY),
                QStringList{QStringLiteral("assess"), planbase(), file} + common);
        QVERIFY(p.waitForFinished(60000));
        QCOMPARE(p.exitCode(), 0);
        const QJsonArray assessed =
            QJsonDocument::fromJson(p.readAllStandardOutput()).object()[u"plans"].toArray();
        const QJsonArray plans = cell.value(QStringLiteral("plans")).toArray();
        QCOMPARE(cell.value(QStringLiteral("applicable")).toInt(), int(assessed.size()));
        QCOMPARE(plans.size(), assessed.size());
        QString top;
        double best = -1;
        for (qsizetype i = 0; i < assessed.size(); ++i) {
            const QJsonObject a = assessed[i].toObject();
            QCOMPARE(plans[i].toObject()[u"plan"].toString(), a[u"plan"].toString());
            QCOMPARE(plans[i].toObject()[u"probability"].toDouble(), a[u"probability"].toDouble());
            if (a[u"probability"].toDouble() > best) {
                best = a[u"probability"].toDouble();
                top = a[u"plan"].toString();
            }
        }
        if (assessed.isEmpty()) {
            QVERIFY(cell.value(QStringLiteral("top")).isNull());
            QCOMPARE(cell.value(QStringLiteral("probability")).toDouble(), 0.0);
        } else {
            QCOMPARE(cell.value(QStringLiteral("top")).toString(), top);
            QCOMPARE(cell.value(QStringLiteral("probability")).toDouble(), best);
        }
    }
}

void TestMapCli::noBallCarrierIsAnError()
{
    const QString far = writeTemp(QStringLiteral("far.situation.xml"),
                                  "<situation><ball x=\"4000\" y=\"2000\"/>"
                                  "<own><robot id=\"1\" region=\"34\"/></own></situation>\n");
    const Run r = coach({planbase(), far, QStringLiteral("--json")});
    QCOMPARE(r.code, 1);
    QVERIFY(r.out.isEmpty());
    QVERIFY2(r.err.startsWith("coach map: ") && r.err.contains("no ball carrier"),
             r.err.constData());
}

void TestMapCli::badArguments()
{
    QCOMPARE(coach({planbase()}).code, 2);
    QCOMPARE(coach({planbase(), counterAttack(), QStringLiteral("--output"),
                    mDir.filePath(QStringLiteral("x.jpg"))})
                 .code,
             2);
    QCOMPARE(coach({planbase(), counterAttack(), QStringLiteral("--output"),
                    mDir.filePath(QStringLiteral("x.png")), QStringLiteral("--size"),
                    QStringLiteral("10x10")})
                 .code,
             2);
    QCOMPARE(coach({planbase(), counterAttack(), QStringLiteral("--failure-factor"),
                    QStringLiteral("x")})
                 .code,
             2);
}

// The picture: the requested size, a filled and labelled cell where a plan
// is applicable, the bare field where none is.
void TestMapCli::drawsTheMap()
{
    const QString file = mDir.filePath(QStringLiteral("map.png"));
    const QSize size(640, 400);
    const Run r = coach({planbase(), counterAttack(), QStringLiteral("--output"), file,
                         QStringLiteral("--size"), QStringLiteral("640x400")});
    QVERIFY2(r.code == 0, r.err.constData());
    QVERIFY(r.out.contains("map.png: 640x400"));
    const QImage image = QImage(file).convertToFormat(QImage::Format_RGB32);
    QCOMPARE(image.size(), size);

    const Planbase pb = *readPlanbaseFile(planbase()).value;
    const Coach c(pb);
    const CoachMap map = *computeCoachMap(c, *readSituationFile(counterAttack()).value, nullptr);
    const ViewTransform view = fitSceneView(buildCoachMapScene(pb, map), QSizeF(size));
    // A point inside the cell, away from its number, its label and the grid.
    auto colourIn = [&](int region) {
        const Vec2 p = Field().regionMin(region) + Vec2(120, 120);
        return image.pixelColor(view.fieldToView(p).toPoint());
    };
    auto distance = [](const QColor &a, const QColor &b) {
        return std::abs(a.red() - b.red()) + std::abs(a.green() - b.green()) +
               std::abs(a.blue() - b.blue());
    };
    QVERIFY(map.cells[0].top < 0 && map.cells[1].top < 0); // own corner: nothing
    QVERIFY(map.cells[45].top >= 0 && map.cells[39].top >= 0);
    QVERIFY2(distance(colourIn(1), colourIn(2)) < 12, "two empty cells look alike");
    QVERIFY2(distance(colourIn(1), colourIn(46)) > 60, "a cell with a plan is filled");
    QVERIFY2(distance(colourIn(1), colourIn(40)) > 60, "a cell with a plan is filled");
    // The label: the centre of a cell with a plan has text of its own.
    auto inkAround = [&](int region) {
        const QPoint c = view.fieldToView(Field().regionCenter(region)).toPoint();
        QSet<QRgb> colours;
        for (int dy = -8; dy <= 8; ++dy)
            for (int dx = -20; dx <= 20; ++dx)
                colours.insert(image.pixel(c + QPoint(dx, dy)));
        return colours.size();
    };
    QVERIFY2(inkAround(46) > 2 * inkAround(2), "labels are drawn");
}

QTEST_MAIN(TestMapCli)
#include "tst_map_cli.moc"
