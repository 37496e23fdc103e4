// SPDX-License-Identifier: GPL-3.0-or-later
// Our own .proto files against bytes computed by hand from the protobuf
// encoding rules: tags, varints, zig-zag, fixed32/64, packed repeats. If a
// field number or a scalar type were wrong, these bytes would differ.
#include "ssl/refereestate.h"

#include "ssl_referee.pb.h"
#include "ssl_vision_wrapper.pb.h"

#include <QTest>

using namespace sc::ssl;

namespace {

QByteArray hex(const char *text)
{
    return QByteArray::fromHex(text);
}

template <class Message> QByteArray bytesOf(const Message &m)
{
    const std::string s = m.SerializeAsString();
    return QByteArray(s.data(), qsizetype(s.size()));
}

template <class Message> Message parsed(const QByteArray &bytes)
{
    Message m;
    if (!m.ParseFromArray(bytes.constData(), int(bytes.size())))
        qFatal("the hand-made bytes do not parse");
    return m;
}

} // namespace

class TestSslWire : public QObject
{
    Q_OBJECT
private slots:
    void detectionVarintsAndFixed();
    void negativeInt32TakesTenBytes();
    void wrapperNestsLengthDelimited();
    void refereeZigZag();
    void refereeFields();
    void packedAndUnpackedCardTimes();
    void refereeRoundTrip();
    void refereeStateFromBytes();
    void refereeStateRejectsMissingCommand();
};

void TestSslWire::detectionVarintsAndFixed()
{
    vision::DetectionFrame f;
    f.set_frame_number(300); // field 1 varint: 08, 300 = ac 02
    f.set_t_capture(1.0);    // field 2 fixed64: 11, IEEE 754 1.0 little-endian
    f.set_camera_id(2);      // field 4 varint: 20 02
    QCOMPARE(bytesOf(f), hex("08ac02"
                             "11000000000000f03f"
                             "2002"));

    vision::DetectionBall b;
    b.set_confidence(1.0f); // field 1 fixed32: 0d 0000803f
    b.set_x(-2.0f);         // field 3 fixed32: 1d 000000c0
    QCOMPARE(bytesOf(b), hex("0d0000803f"
                             "1d000000c0"));

    vision::DetectionRobot r;
    r.set_robot_id(5);       // field 2 varint: 10 05
    r.set_orientation(0.5f); // field 5 fixed32: 2d 0000003f
    r.set_height(140.0f);    // field 8 fixed32: 45 00000c43
    QCOMPARE(bytesOf(r), hex("1005"
                             "2d0000003f"
                             "4500000c43"));
    const auto back = parsed<vision::DetectionRobot>(hex("1005"
                                                         "2d0000003f"
                                                         "4500000c43"));
    QCOMPARE(back.robot_id(), 5u);
    QCOMPARE(back.height(), 140.0f);
}

void TestSslWire::negativeInt32TakesTenBytes()
{
    vision::GeometryFieldSize g;
    g.set_field_length(-1); // int32 -1: sign-extended to 64 bits, 10 varint bytes
    QCOMPARE(bytesOf(g), hex("08ffffffffffffffffff01"));
    g.set_field_length(9000); // 9000 = 0x2328: a8 46
    g.set_field_width(6000);  // field 2: 10, 6000 = 0x1770: f0 2e
    QCOMPARE(bytesOf(g), hex("08a846"
                             "10f02e"));
    g.set_ball_radius(21.5f); // field 14 fixed32: 75 0000ac41
    QCOMPARE(bytesOf(g), hex("08a846"
                             "10f02e"
                             "750000ac41"));
}

void TestSslWire::wrapperNestsLengthDelimited()
{
    vision::WrapperPacket w;
    w.mutable_detection()->set_camera_id(1);                      // 0a 02 | 20 01
    w.mutable_geometry()->mutable_field()->set_field_width(6000); // 12 05 | 0a 03 | 10 f0 2e
    w.set_source(vision::SOURCE_GRSIM);                           // 18 04
    QCOMPARE(bytesOf(w), hex("0a022001"
                             "12050a0310f02e"
                             "1804"));
    const auto back = parsed<vision::WrapperPacket>(hex("0a022001"
                                                        "12050a0310f02e"
                                                        "1804"));
    QCOMPARE(back.detection().camera_id(), 1u);
    QCOMPARE(back.geometry().field().field_width(), 6000);
}

void TestSslWire::refereeZigZag()
{
    referee::Referee m;
    m.set_stage_time_left(-1); // sint64 field 3: 18, zig-zag(-1) = 1
    QCOMPARE(bytesOf(m), hex("1801"));
    m.set_stage_time_left(-2); // zig-zag(-2) = 3
    QCOMPARE(bytesOf(m), hex("1803"));
    m.set_stage_time_left(150); // zig-zag(150) = 300 = ac 02
    QCOMPARE(bytesOf(m), hex("18ac02"));
    // current_action_time_remaining is a plain int64: -1 is 10 bytes.
    referee::Referee n;
    n.set_current_action_time_remaining(-1); // field 15: 78
    QCOMPARE(bytesOf(n), hex("78ffffffffffffffffff01"));
}

void TestSslWire::refereeFields()
{
    referee::Referee m;
    m.set_packet_timestamp(1);                        // 08 01
    m.set_stage(referee::Referee::NORMAL_FIRST_HALF); // 10 01
    m.set_command(referee::Referee::FORCE_START);     // 20 03
    m.set_command_counter(300);                       // 28 ac 02
    m.mutable_yellow()->set_name("Y");                // 3a 03 | 0a 01 59
    m.mutable_blue()->set_score(2);                   // 42 02 | 10 02
    m.set_blue_team_on_positive_half(true);           // 50 01
    m.set_next_command(referee::Referee::STOP);       // 60 01
    m.set_source_identifier("u");                     // 92 01 01 75 (field 18 needs 2 tag bytes)
    QCOMPARE(bytesOf(m), hex("0801"
                             "1001"
                             "2003"
                             "28ac02"
                             "3a030a0159"
                             "42021002"
                             "5001"
                             "6001"
                             "92010175"));
}

void TestSslWire::packedAndUnpackedCardTimes()
{
    referee::Referee::TeamInfo t;
    t.add_yellow_card_times(1);
    t.add_yellow_card_times(300);
    // Packed: field 4, wire type 2 (22), 3 bytes of varints.
    QCOMPARE(bytesOf(t), hex("220301ac02"));
    // A sender that does not pack (field 4, wire type 0, twice) is read the same.
    const auto back = parsed<referee::Referee::TeamInfo>(hex("2001"
                                                             "20ac02"));
    QCOMPARE(back.yellow_card_times_size(), 2);
    QCOMPARE(back.yellow_card_times(1), 300u);
}

void TestSslWire::refereeRoundTrip()
{
    referee::Referee m;
    m.set_packet_timestamp(1734000000000000ull);
    m.set_stage(referee::Referee::NORMAL_SECOND_HALF);
    m.set_stage_time_left(-5000000);
    m.set_command(referee::Referee::BALL_PLACEMENT_BLUE);
    m.set_command_counter(4000000000u);
    m.set_command_timestamp(1734000000000001ull);
    m.mutable_yellow()->set_name("Yellow team");
    m.mutable_yellow()->set_score(3);
    m.mutable_yellow()->add_yellow_card_times(120000000);
    m.mutable_blue()->set_name("Blue team");
    m.mutable_designated_position()->set_x(-1500.5f);
    m.set_blue_team_on_positive_half(false);
    m.add_game_events("\x0a\x00", 2);
    const auto back = parsed<referee::Referee>(bytesOf(m));
    QCOMPARE(bytesOf(back), bytesOf(m));
    QCOMPARE(back.stage_time_left(), -5000000);
    QCOMPARE(back.command_counter(), 4000000000u);
    QCOMPARE(back.designated_position().x(), -1500.5f);
}

void TestSslWire::refereeStateFromBytes()
{
    // stage 1, command FORCE_START, counter 7, yellow {name "Y", score 1},
    // blue {name "B", score 2}, blue_team_on_positive_half.
    const QByteArray bytes = hex("1001"
                                 "2003"
                                 "2807"
                                 "3a050a01591001"
                                 "42050a01421002"
                                 "5001");
    const auto s = RefereeState::parse(bytes);
    QVERIFY(s);
    QCOMPARE(s->command, 3);
    QCOMPARE(s->commandName(), QStringLiteral("FORCE_START"));
    QVERIFY(s->isRunning());
    QCOMPARE(s->commandCounter, 7u);
    QCOMPARE(s->yellow.name, QStringLiteral("Y"));
    QCOMPARE(s->blue.score, 2u);
    QCOMPARE(s->blueOnPositiveHalf, std::optional<bool>(true));
    QVERIFY(s->ownGoalOnPositiveX(TeamColor::Blue));
    QVERIFY(!s->ownGoalOnPositiveX(TeamColor::Yellow));
}

void TestSslWire::refereeStateRejectsMissingCommand()
{
    QVERIFY(!RefereeState::parse(hex("1001"
                                     "3a00"
                                     "4200")));   // no command
    QVERIFY(!RefereeState::parse(hex("ffffff"))); // not protobuf
    // An unknown command number (99, a newer game controller's) is kept as
    // its number: not known, not running (the Coach idles).
    const auto unknown = RefereeState::parse(hex("1001"
                                                 "2063"
                                                 "3a00"
                                                 "4200"));
    QVERIFY(unknown);
    QCOMPARE(unknown->command, 99);
    QVERIFY(!unknown->isKnownCommand());
    QVERIFY(!unknown->isRunning());
    QCOMPARE(unknown->commandName(), QStringLiteral("99"));
    // So is an unknown stage (40).
    QCOMPARE(RefereeState::parse(hex("1028"
                                     "2001"
                                     "3a00"
                                     "4200"))
                 .value_or(RefereeState{})
                 .stage,
             40);
}

QTEST_GUILESS_MAIN(TestSslWire)
#include "tst_ssl_wire.moc"
