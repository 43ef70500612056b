#include "server/daemon_config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "server/token_auth.h"

namespace dynderiv::server {
namespace {

using ::testing::HasSubstr;

std::string WriteConfig(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path.string();
}

TEST(DaemonConfigTest, TheExampleConfigLoadsWithItsTokenFiles) {
  auto config =
      LoadDaemonConfig(DYNDERIV_SOURCE_DIR "/deploy/dynderivd.example.json");
  // Its token files live under /etc on a real host.
  EXPECT_EQ(config.status().code(), absl::StatusCode::kNotFound);
  EXPECT_THAT(config.status().message(),
              HasSubstr("tokens[0].token_file /etc/dynderiv/tokens/"));
}

TEST(DaemonConfigTest, TheSlurmExampleLoadsAndEveryBadSlurmKeyIsNamed) {
  auto config = LoadDaemonConfig(DYNDERIV_SOURCE_DIR
                                 "/deploy/slurm/dynderivd.slurm.example.json");
  ASSERT_TRUE(config.ok()) << config.status();
  EXPECT_EQ(config->executor, "slurm");
  EXPECT_EQ(config->slurm.cpus_per_task, 8);
  EXPECT_EQ(config->slurm.extra_sbatch_args,
            std::vector<std::string>{"--mem-per-cpu=2G"});
  EXPECT_EQ(config->slurm.poll_interval, std::chrono::seconds(30));
  EXPECT_EQ(config->slurm.time_limit.max_minutes, 720);
  EXPECT_TRUE(ValidateDaemonConfig(*config).ok());

  auto unknown = LoadDaemonConfig(
      WriteConfig("s1.json", R"({"slurm": {"partion": "cfd"}})"));
  EXPECT_THAT(unknown.status().message(),
              HasSubstr("slurm.partion is not a known key"));
  auto args = LoadDaemonConfig(
      WriteConfig("s2.json", R"({"slurm": {"sbatch_args": ["-N", 2]}})"));
  EXPECT_THAT(args.status().message(),
              HasSubstr("slurm.sbatch_args[1] must be a string"));

  DaemonConfig c;
  c.executor = "kubernetes";
  EXPECT_THAT(ValidateDaemonConfig(c).message(),
              HasSubstr("executor = \"kubernetes\" is not one of local, "
                        "slurm"));
  c.executor = "slurm";
  EXPECT_TRUE(ValidateDaemonConfig(c).ok());
  c.slurm.time_limit.min_minutes = 30;
  c.slurm.time_limit.max_minutes = 20;
  EXPECT_THAT(ValidateDaemonConfig(c).message(),
              HasSubstr("slurm.time_limit: min_minutes = 30 and max_minutes "
                        "= 20"));
  c.slurm.time_limit = {};
  c.slurm.poll_interval = std::chrono::milliseconds(10);
  EXPECT_THAT(ValidateDaemonConfig(c).message(),
              HasSubstr("slurm.poll_interval_s = 0.01 is outside"));
  c.slurm.poll_interval = std::chrono::seconds(30);
  c.slurm.worker_listen = "0.0.0.0:50052";
  EXPECT_THAT(ValidateDaemonConfig(c).message(),
              HasSubstr("slurm.worker_listen = 0.0.0.0:50052 is not loopback"));
  c.allow_remote = true;
  EXPECT_TRUE(ValidateDaemonConfig(c).ok());
  c.slurm.retry_limit = -1;
  EXPECT_THAT(ValidateDaemonConfig(c).message(),
              HasSubstr("slurm.retry_limit = -1 is outside [0, 100]"));
}

TEST(DaemonConfigTest, KeysTypesAndRulesAreChecked) {
  auto unknown = LoadDaemonConfig(WriteConfig("c1.json", R"({"wokers": 2})"));
  EXPECT_THAT(unknown.status().message(),
              HasSubstr("c1.json: wokers is not a known key"));
  auto type = LoadDaemonConfig(WriteConfig("c2.json", R"({"workers": "2"})"));
  EXPECT_THAT(type.status().message(), HasSubstr("workers must be an integer"));
  auto nested = LoadDaemonConfig(
      WriteConfig("c3.json", R"({"limits": {"max_cels": 5}})"));
  EXPECT_THAT(nested.status().message(),
              HasSubstr("limits.max_cels is not a known key"));
  const std::string secret =
      WriteConfig("token", "  s3cret-token-0123456789\n");
  auto ok = LoadDaemonConfig(WriteConfig(
      "c4.json", R"({"workers": 2, "tokens": [{"name": "ci", "token_file": ")" +
                     secret + R"(", "role": "read"}]})"));
  ASSERT_TRUE(ok.ok()) << ok.status();
  EXPECT_EQ(ok->tokens[0].token, "s3cret-token-0123456789");
  EXPECT_TRUE(ValidateDaemonConfig(*ok).ok());

  DaemonConfig c;
  c.listen = "0.0.0.0:50051";
  EXPECT_THAT(ValidateDaemonConfig(c).message(), HasSubstr("--allow-remote"));
  c.allow_remote = true;
  EXPECT_THAT(ValidateDaemonConfig(c).message(), HasSubstr("bearer tokens"));
  c.tokens = ok->tokens;
  EXPECT_TRUE(ValidateDaemonConfig(c).ok());
  c.tls_cert = "cert.pem";
  EXPECT_THAT(ValidateDaemonConfig(c).message(),
              HasSubstr("both cert and key"));
  EXPECT_TRUE(IsLoopbackAddress("127.0.0.1:1"));
  EXPECT_TRUE(IsLoopbackAddress("localhost:1"));
  EXPECT_TRUE(IsLoopbackAddress("[::1]:1"));
  EXPECT_TRUE(IsLoopbackAddress("unix:/run/dynderiv.sock"));
  EXPECT_FALSE(IsLoopbackAddress("0.0.0.0:1"));
  EXPECT_FALSE(IsLoopbackAddress("[::]:1"));
  EXPECT_FALSE(IsLoopbackAddress("10.0.0.1:1"));
}

TEST(TokenAuthenticatorTest, RolesAreOrderedAndTokensNeverEchoed) {
  TokenAuthenticator auth({{"ci", "read-token-0123456789", Role::kRead},
                           {"alice", "submit-token-012345678", Role::kSubmit}});
  auto reader =
      auth.Authorize("Bearer read-token-0123456789", Role::kRead, "GetCase");
  ASSERT_TRUE(reader.ok());
  EXPECT_EQ(reader->name, "ci");
  auto denied = auth.Authorize("Bearer read-token-0123456789", Role::kSubmit,
                               "SubmitCase");
  EXPECT_EQ(denied.status().code(), absl::StatusCode::kPermissionDenied);
  EXPECT_THAT(denied.status().message(),
              HasSubstr("\"ci\" has the read role; SubmitCase needs submit"));
  EXPECT_THAT(denied.status().message(),
              ::testing::Not(HasSubstr("read-token")));
  EXPECT_EQ(auth.Authorize("", Role::kRead, "GetCase").status().code(),
            absl::StatusCode::kUnauthenticated);
  EXPECT_EQ(auth.Authorize("Basic abc", Role::kRead, "GetCase").status().code(),
            absl::StatusCode::kUnauthenticated);
  EXPECT_EQ(auth.Authorize("Bearer guess-0123456789", Role::kRead, "x")
                .status()
                .code(),
            absl::StatusCode::kUnauthenticated);
  EXPECT_TRUE(
      auth.Authorize("Bearer submit-token-012345678", Role::kRead, "x").ok());
  TokenAuthenticator open({});
  EXPECT_EQ(open.Authorize("", Role::kAdmin, "x")->role, Role::kAdmin);
}

// The one header parser, the clients' and the Slurm workers'.
TEST(TokenAuthenticatorTest, BearerTokenReadsBothSpellingsAndNothingElse) {
  EXPECT_EQ(*BearerToken("Bearer abc "), "abc");
  EXPECT_EQ(*BearerToken("bearer  abc"), "abc");
  EXPECT_EQ(BearerToken("Basic abc").status().code(),
            absl::StatusCode::kUnauthenticated);
  EXPECT_EQ(BearerToken("Bearerabc").status().code(),
            absl::StatusCode::kUnauthenticated);
  EXPECT_EQ(BearerToken("").status().code(),
            absl::StatusCode::kUnauthenticated);
}

}  // namespace
}  // namespace dynderiv::server
