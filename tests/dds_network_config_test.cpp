// The DDS network of a deployment (fleet_api/domain_config.hpp, network_file.hpp,
// domain_flags.hpp): the Cyclone XML it gives, the file's errors naming the field, the flags and
// CYCLONEDDS_URI, and real participants created with a chosen network. The cross-host test is
// tests/netns_fleet_test.sh. The participants here use domain ids 150 and 152
// (fleet_api/README.md lists every test's).
#include <gtest/gtest.h>
#include <stdlib.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "base/command_line.hpp"
#include "fleet_api/domain_flags.hpp"
#include "fleet_api/fleet_dds.hpp"
#include "fleet_api/network_file.hpp"

namespace lf::test {
namespace {

using namespace std::chrono_literals;

// The message of the exception `run` throws, or "" when it throws none.
template <class Error, class Run>
std::string error_of(Run run) {
  try {
    run();
  } catch (const Error& error) {
    return error.what();
  }
  return "";
}

// Sets CYCLONEDDS_URI for one test and restores it after.
class ScopedCycloneUri {
 public:
  explicit ScopedCycloneUri(const char* value) {
    if (const char* old = std::getenv("CYCLONEDDS_URI")) old_ = old;
    if (value != nullptr) {
      setenv("CYCLONEDDS_URI", value, 1);
    } else {
      unsetenv("CYCLONEDDS_URI");
    }
  }
  ~ScopedCycloneUri() {
    if (old_) {
      setenv("CYCLONEDDS_URI", old_->c_str(), 1);
    } else {
      unsetenv("CYCLONEDDS_URI");
    }
  }
  ScopedCycloneUri(const ScopedCycloneUri&) = delete;
  ScopedCycloneUri& operator=(const ScopedCycloneUri&) = delete;

 private:
  std::optional<std::string> old_;
};

std::filesystem::path write_file(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::path(testing::TempDir()) / name;
  std::ofstream(path) << text;
  return path;
}

TEST(DdsNetworkConfig, TheDefaultIsLoopbackWithUnicastDiscovery) {
  // Exactly the configuration every process used before networks were configurable.
  EXPECT_EQ(dds::domain_config_xml({}),
            "<CycloneDDS><Domain id=\"any\"><General><Interfaces><NetworkInterface name=\"lo\"/>"
            "</Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery>"
            "<ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>20"
            "</MaxAutoParticipantIndex><Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery>"
            "</Domain></CycloneDDS>");
  EXPECT_EQ(dds::describe_network({}), "loopback");
}

TEST(DdsNetworkConfig, ALanNetworkListsItsInterfacesAndPeers) {
  dds::DomainConfig config;
  config.network = {.interfaces = {"lf0", "10.77.0.0"},
                    .peers = {"10.77.0.1", "agent-host-2:7410"},
                    .multicast = true,
                    .participant_index = 4,
                    .max_participant_index = 9};
  const std::string xml = dds::domain_config_xml(config);
  EXPECT_NE(xml.find("<NetworkInterface name=\"lf0\"/>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<NetworkInterface address=\"10.77.0.0\"/>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<Peer address=\"10.77.0.1\"/><Peer address=\"agent-host-2:7410\"/>"),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<AllowMulticast>true</AllowMulticast>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<ParticipantIndex>4</ParticipantIndex>"), std::string::npos) << xml;
  EXPECT_EQ(dds::describe_network(config),
            "interfaces lf0 (+1), peers 10.77.0.1 (+1), multicast on");
}

TEST(DdsNetworkConfig, WriteBatchingIsCyclonesWriteBatchOnAnyNetwork) {
  dds::DomainConfig config;
  EXPECT_EQ(config.write_batching, false);
  config.write_batching = true;
  const std::string xml = dds::domain_config_xml(config);
  EXPECT_NE(xml.find("<Internal><WriteBatch>true</WriteBatch></Internal>"), std::string::npos)
      << xml;
  // A CYCLONEDDS_URI is kept as it is, with the setting merged after it.
  config.cyclone_uri = "file:///etc/lf/cyclone.xml";
  EXPECT_EQ(dds::domain_config_xml(config),
            "file:///etc/lf/cyclone.xml,<CycloneDDS><Domain id=\"any\"><Internal><WriteBatch>"
            "true</WriteBatch></Internal></Domain></CycloneDDS>");
}

TEST(DdsNetworkConfig, NamesThatWouldBreakTheXmlAreRefusedByField) {
  dds::DomainConfig config;
  config.network.peers = {"10.0.0.1", "10.0.0.2\"/><Peer address=\"evil"};
  EXPECT_EQ(error_of<std::invalid_argument>([&] {
              dds::validate(config);
            }).rfind("DomainConfig.network.peers[1]: ", 0),
            0u);
  config.network.peers = {"10.0.0.1"};
  config.network.interfaces = {"eth0<"};
  EXPECT_EQ(error_of<std::invalid_argument>([&] {
              dds::validate(config);
            }).rfind("DomainConfig.network.interfaces[0]: ", 0),
            0u);
  config.network.interfaces = {};
  EXPECT_EQ(error_of<std::invalid_argument>([&] { dds::validate(config); }),
            "DomainConfig.network.interfaces: at least one is needed");
}

TEST(DdsNetworkConfig, NoPeersNeedsMulticastAndAFixedIndexFitsTheLimit) {
  dds::DomainConfig config;
  config.network.peers = {};
  EXPECT_EQ(error_of<std::invalid_argument>([&] { dds::validate(config); }),
            "DomainConfig.network.peers: at least one is needed");
  config.network.multicast = true;
  EXPECT_NO_THROW(dds::validate(config));
  config.network.participant_index = 21;
  EXPECT_EQ(error_of<std::invalid_argument>([&] { dds::validate(config); }),
            "DomainConfig.network.participant_index: 21 is outside 0..20 (max_participant_index)");
}

TEST(DdsNetworkFile, ReadsEveryFieldAndKeepsDefaultsForOmittedOnes) {
  const dds::NetworkConfig network = dds::parse_network_config(
      R"({"interfaces": ["lf0"], "peers": ["10.77.0.1", "10.77.0.2"], "multicast": false,
          "participant_index": 3, "max_participant_index": 9})");
  EXPECT_EQ(network.interfaces, std::vector<std::string>{"lf0"});
  EXPECT_EQ(network.peers, (std::vector<std::string>{"10.77.0.1", "10.77.0.2"}));
  EXPECT_FALSE(network.multicast);
  EXPECT_EQ(network.participant_index, 3);
  EXPECT_EQ(network.max_participant_index, 9);

  const dds::NetworkConfig defaults = dds::parse_network_config(R"({"participant_index": "auto"})");
  EXPECT_EQ(defaults.interfaces, std::vector<std::string>{"lo"});
  EXPECT_EQ(defaults.peers, std::vector<std::string>{"127.0.0.1"});
  EXPECT_FALSE(defaults.participant_index);
}

TEST(DdsNetworkFile, ErrorsNameTheFieldAndTheFile) {
  const auto error = [](const std::string& text) {
    return error_of<dds::NetworkFileError>([&] { dds::parse_network_config(text); });
  };
  EXPECT_EQ(error(R"({"peer": ["10.0.0.1"]})"),
            "peer: unknown field (expected interfaces, peers, multicast, participant_index, "
            "max_participant_index, security)");
  EXPECT_EQ(error(R"({"multicast": "yes"})"),
            "multicast: expected true or false, got string \"yes\"");
  EXPECT_EQ(error(R"({"peers": ["10.0.0.1", 7]})").rfind("peers[1]: ", 0), 0u);
  EXPECT_EQ(error(R"({"peers": ["10.0.0.0/24"]})").rfind("peers[0]: '10.0.0.0/24' is not", 0), 0u);
  EXPECT_EQ(error(R"({"participant_index": 30})").rfind("participant_index: ", 0), 0u);
  EXPECT_EQ(error("{").rfind("malformed JSON", 0), 0u) << error("{");

  const auto file = write_file("network_bad.json", R"({"peers": []})");
  EXPECT_EQ(error_of<dds::NetworkFileError>([&] { dds::read_network_file(file); }),
            file.string() + ": peers: at least one is needed");
  EXPECT_EQ(error_of<dds::NetworkFileError>([&] {
              dds::read_network_file("/no/such/net.json");
            }).rfind("cannot read '/no/such/net.json'", 0),
            0u);
}

dds::DomainConfig parsed(const std::vector<std::string>& arguments) {
  dds::DomainConfig config;
  base::CommandLine cli("usage");
  dds::add_domain_flags(cli, config);
  cli.parse(arguments);
  return config;
}

TEST(DdsDomainFlags, CycloneDdsUriIsTheNetworkUnlessAFileIsGiven) {
  const auto file =
      write_file("network_lan.json", R"({"interfaces": ["lf0"], "peers": ["10.77.0.1"]})");
  {
    const ScopedCycloneUri unset(nullptr);
    const dds::DomainConfig config = parsed({"--domain", "7"});
    EXPECT_EQ(config.domain_id, 7u);
    EXPECT_EQ(dds::describe_network(config), "loopback");
  }
  const ScopedCycloneUri uri("<CycloneDDS><Domain><General/></Domain></CycloneDDS>");
  EXPECT_EQ(parsed({}).cyclone_uri, "<CycloneDDS><Domain><General/></Domain></CycloneDDS>");
  EXPECT_EQ(dds::describe_network(parsed({})), "CYCLONEDDS_URI");
  const dds::DomainConfig from_file = parsed({"--dds-network", file.string()});
  EXPECT_TRUE(from_file.cyclone_uri.empty());
  EXPECT_EQ(from_file.network.interfaces, std::vector<std::string>{"lf0"});
}

TEST(DdsDomainFlags, BadFlagsNameTheFlag) {
  const auto usage_error = [](const std::vector<std::string>& arguments) {
    return error_of<base::UsageError>([&] { parsed(arguments); });
  };
  const auto file = write_file("network_ok.json", R"({"max_participant_index": 5})");
  EXPECT_EQ(usage_error({"--dds-network", "/no/such.json"}).rfind("--dds-network: cannot read", 0),
            0u);
  for (const auto& order :
       {std::vector<std::string>{"--max-participant-index", "3", "--dds-network", file.string()},
        std::vector<std::string>{"--dds-network", file.string(), "--max-participant-index", "3"}}) {
    EXPECT_EQ(usage_error(order),
              "--max-participant-index: give it in the --dds-network file (max_participant_index)");
  }
  EXPECT_EQ(usage_error({"--dds-identity", "agents1", "--dds-network", file.string()})
                .rfind("--dds-identity: the DDS network is not secure", 0),
            0u);
  EXPECT_EQ(usage_error({"--dds-identity", "a/b"}).rfind("--dds-identity: expected 1 to 64", 0),
            0u);
  EXPECT_EQ(usage_error({"--domain", "233"}).rfind("--domain: expected an integer in [0, 232]", 0),
            0u);
}

// The files of a secure network as scripts/make_dds_certs.sh names them (empty here: the XML and
// the paths are what is tested; tests/netns_fleet_integration_test.cpp runs real ones).
std::filesystem::path fake_certificates(const std::string& name,
                                        const std::vector<std::string>& identities) {
  const auto dir = std::filesystem::path(testing::TempDir()) / name;
  std::filesystem::create_directories(dir);
  for (const char* file : {"identity_ca.pem", "permissions_ca.pem", "governance.p7s"})
    std::ofstream(dir / file) << "x";
  for (const std::string& identity : identities)
    for (const char* suffix : {".pem", ".key", "_permissions.p7s"})
      std::ofstream(dir / (identity + suffix)) << "x";
  return dir;
}

TEST(DdsNetworkFile, ASecureNetworkNamesItsFilesFromTheDirectoryAndTheIdentity) {
  const auto dir = fake_certificates("certs_ok", {"server", "agents1"});
  const auto file = write_file("certs_ok_network.json",
                               R"({"security": {"directory": "certs_ok", "identity": "server"}})");
  const dds::NetworkConfig network = dds::read_network_file(file);
  ASSERT_TRUE(network.security);
  EXPECT_EQ(network.security->certificate, (dir / "server.pem").lexically_normal().string());
  EXPECT_EQ(network.security->permissions,
            (dir / "server_permissions.p7s").lexically_normal().string());
  EXPECT_EQ(network.security->governance, (dir / "governance.p7s").lexically_normal().string());

  const std::string xml = dds::domain_config_xml({.network = network});
  EXPECT_NE(xml.find("<Security><Authentication><Library path=\"/usr/lib/x86_64-linux-gnu/"
                     "libddsc0debian/libdds_security_auth.so\""),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<IdentityCertificate>file:" + network.security->certificate),
            std::string::npos);
  EXPECT_NE(xml.find("<Permissions>file:" + network.security->permissions), std::string::npos);

  const dds::SecurityFiles agent = dds::with_identity(*network.security, "agents1");
  EXPECT_EQ(agent.private_key, (dir / "agents1.key").lexically_normal().string());
  EXPECT_EQ(agent.identity_ca, network.security->identity_ca);
  EXPECT_THROW(dds::with_identity(*network.security, "agents9"), dds::NetworkFileError);

  // The flag names the identity for a shared file.
  const dds::DomainConfig flagged =
      parsed({"--dds-network", file.string(), "--dds-identity", "agents1"});
  EXPECT_EQ(flagged.network.security->certificate,
            (dir / "agents1.pem").lexically_normal().string());
}

TEST(DdsNetworkFile, ASecureNetworkWithoutItsFilesNamesTheMissingOne) {
  fake_certificates("certs_partial", {});
  const auto file =
      write_file("certs_partial_network.json",
                 R"({"security": {"directory": "certs_partial", "identity": "cf01"}})");
  const std::string error = error_of<dds::NetworkFileError>([&] { dds::read_network_file(file); });
  EXPECT_EQ(error.rfind(file.string() + ": security: cannot read '", 0), 0u) << error;
  EXPECT_NE(error.find("cf01.pem'"), std::string::npos) << error;
  EXPECT_EQ(error_of<dds::NetworkFileError>([&] {
              dds::parse_network_config(R"({"security": {"directory": "d", "identity": "../x"}})");
            }).rfind("security.identity: expected 1 to 64", 0),
            0u);
  dds::DomainConfig config;
  config.network.security = dds::SecurityFiles{"ca.pem", "a<b>.pem", "k", "p", "g", "q"};
  EXPECT_EQ(error_of<std::invalid_argument>([&] {
              dds::validate(config);
            }).rfind("DomainConfig.network.security.certificate: ", 0),
            0u);
}

TEST(DdsNetworkConfig, ParticipantsOnAChosenNetworkExchangePlans) {
  dds::DomainConfig config{.domain_id = 150};
  config.network = {.interfaces = {"127.0.0.1"}, .peers = {"127.0.0.1"}, .participant_index = 7};
  const dds::Participant server(config);
  const dds::Participant agent(server.domain());
  dds::PlanWriter plans(server);
  dds::PlanReader reader(agent);
  ASSERT_TRUE(reader.wait_for_writers(1, 10s));
  fleet::PlanMessage plan;
  plan.robot = "cf01";
  plan.plan_id = 1;
  plan.dt = 0.2;
  plan.waypoints = {{0, 0, 1}, {0.2, 0, 1}};
  plans.write(plan);
  ASSERT_TRUE(reader.wait_for_data(10s));
  EXPECT_EQ(reader.take().at(0).robot, "cf01");
}

TEST(DdsNetworkConfig, AnInterfaceThatDoesNotExistFailsNamingTheNetwork) {
  dds::DomainConfig config{.domain_id = 152};
  config.network.interfaces = {"no-such-if0"};
  const std::string error = error_of<std::runtime_error>([&] { dds::Participant{config}; });
  EXPECT_NE(error.find("create domain 152 (network: interfaces no-such-if0, peers 127.0.0.1, "
                       "multicast off)"),
            std::string::npos)
      << error;
}

}  // namespace
}  // namespace lf::test
