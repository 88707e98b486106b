#include "mission/store/connection_pool.hpp"
#include "mission/store/store.hpp"
#include "mission/store/store_sql.hpp"

namespace vantage::mission {
namespace {

// The columns TokenFromRow reads, of `tokens t LEFT JOIN robots r`; a timestamp that is not set reads as "".
const std::string kTokenSelect =
    "SELECT t.token_id::text, t.role, coalesce(t.robot_id::text, ''), coalesce(r.name, ''), "
    "t.label, " +
    sql::Timestamp("t.created_at") + ", coalesce(" + sql::Timestamp("t.expires_at") + ", ''), coalesce(" +
    sql::Timestamp("t.revoked_at") + ", '') FROM tokens t LEFT JOIN robots r ON r.robot_id = t.robot_id ";

v1::Token TokenFromRow(const pqxx::row& row) {
  v1::Token token;
  token.set_token_id(row[0].as<std::string>());
  token.set_role(row[1].as<std::string>());
  token.set_robot_id(row[2].as<std::string>());
  token.set_robot_name(row[3].as<std::string>());
  token.set_label(row[4].as<std::string>());
  token.set_created_at(row[5].as<std::string>());
  token.set_expires_at(row[6].as<std::string>());
  token.set_revoked_at(row[7].as<std::string>());
  return token;
}

}  // namespace

v1::Token Store::CreateToken(const NewToken& token) {
  if (token.role != "robot" && token.role != "operator" && token.role != "admin") {
    throw store::Invalid("a token's role is robot, operator or admin, not '" + token.role + "'");
  }
  if (token.expires_in_s > kMaxTokenLifetimeS) {
    throw store::Invalid("a token lives at most " + std::to_string(kMaxTokenLifetimeS) + " s (10 years)");
  }
  if ((token.role == "robot") == token.robot_name.empty()) {
    throw store::Invalid(token.role == "robot" ? "a robot token needs the robot's name"
                                               : "only a robot token names a robot");
  }
  return pool_.Run([&](pqxx::connection& connection) {
    pqxx::work tx(connection);
    std::string robot_id;  // empty: none
    if (token.role == "robot") {
      // Registered with its token in one transaction: a refused token leaves no robot behind.
      robot_id = tx.exec_params1(
                       "INSERT INTO robots (name) VALUES ($1) ON CONFLICT (name) DO UPDATE SET name = "
                       "EXCLUDED.name RETURNING robot_id::text",
                       token.robot_name)[0]
                     .as<std::string>();
    }
    const std::string token_id =
        tx.exec_params1(
              "INSERT INTO tokens (digest, role, robot_id, label, expires_at) VALUES ($1, $2, "
              "NULLIF($3, '')::uuid, $4, CASE WHEN $5::bigint = 0 THEN NULL ELSE now() + "
              "make_interval(secs => $5::bigint) END) RETURNING token_id::text",
              token.digest_hex, token.role, robot_id, token.label, static_cast<std::int64_t>(token.expires_in_s))[0]
            .as<std::string>();
    const pqxx::row row = tx.exec_params1(kTokenSelect + "WHERE t.token_id = $1", token_id);
    tx.commit();
    return TokenFromRow(row);
  });
}

std::optional<v1::Token> Store::FindLiveToken(const std::string& digest_hex) {
  return pool_.Run([&](pqxx::connection& connection) -> std::optional<v1::Token> {
    pqxx::work tx(connection);
    const std::optional<pqxx::row> row = sql::FirstRow(
        tx,
        kTokenSelect +
            "WHERE t.digest = $1 AND t.revoked_at IS NULL AND (t.expires_at IS NULL OR t.expires_at > now())",
        digest_hex);
    if (!row) return std::nullopt;
    return TokenFromRow(*row);
  });
}

bool Store::HasLiveTokens() {
  return pool_.Run([&](pqxx::connection& connection) {
    pqxx::work tx(connection);
    return !tx.exec(
                  "SELECT 1 FROM tokens WHERE revoked_at IS NULL AND (expires_at IS NULL OR expires_at > now()) "
                  "LIMIT 1")
                .empty();
  });
}

std::vector<v1::Token> Store::ListTokens() {
  return pool_.Run([&](pqxx::connection& connection) {
    pqxx::work tx(connection);
    std::vector<v1::Token> tokens;
    for (const pqxx::row& row : tx.exec(kTokenSelect + "ORDER BY t.created_at, t.token_id")) {
      tokens.push_back(TokenFromRow(row));
    }
    return tokens;
  });
}

std::optional<v1::Token> Store::RevokeToken(const std::string& token_id) {
  if (!IsUuid(token_id)) return std::nullopt;
  return pool_.Run([&](pqxx::connection& connection) -> std::optional<v1::Token> {
    pqxx::work tx(connection);
    // Revoked once: a repeat keeps the first revocation's time.
    const pqxx::result updated = tx.exec_params(
        "UPDATE tokens SET revoked_at = coalesce(revoked_at, now()) WHERE token_id = $1 RETURNING token_id", token_id);
    if (updated.empty()) return std::nullopt;
    const pqxx::row row = tx.exec_params1(kTokenSelect + "WHERE t.token_id = $1", token_id);
    tx.commit();
    return TokenFromRow(row);
  });
}

}  // namespace vantage::mission
