openapi: 3.0.3
info:
  title: SodaSumo tournament server
  version: 0.1.0
  description: |
    REST API of `sodasumo-server`. Every error is JSON
    `{"error":{"code":"snake_case","message":"one plain sentence", ...}}`; some errors add
    `where` (the field or the model element at fault), `existing_id` or `retry_after`.
    Writes need `Authorization: Bearer <token>` (POST /api/accounts gives a token once).
    Limits (flags in docs/server.md): request body 1 MiB, headers 8 KiB, 30 s to read a
    request; models as docs/models.md; 20 uploads per account per hour; 20 queued
    challenges per account; pages of at most 200, offsets of at most 1000000; leagues as
    docs/leagues.md. Text is UTF-8 everywhere: a target, query parameter or JSON body that is not
    is a 400 (`where` says which), a model file a 422. Integers are whole and in range (a float or
    a number out of range is a 400, never rounded). Any route may answer 500 `internal` (a bug; the
    server goes on) and any write 503 `busy` with Retry-After (the database stayed locked).
    Per client address (docs/security.md, "Budgets and abuse limits"): 20 accounts an hour,
    120 costly requests a minute (uploads, challenges, replays, league writes, WebSocket
    upgrades, validations, previews, evaluations), 10 previews a minute without a token (30 per
    account with one), 60 evaluations an hour per account, 64 open connections; over a limit the answer is 429 `rate_limited` (or
    `too_many_connections`) with `Retry-After` and `retry_after` in seconds.
servers:
  - url: http://127.0.0.1:8080
components:
  securitySchemes:
    bearer:
      type: http
      scheme: bearer
  parameters:
    id:
      name: id
      in: path
      required: true
      schema: {type: integer, minimum: 1}
    offset:
      name: offset
      in: query
      schema: {type: integer, minimum: 0, maximum: 1000000, default: 0}
    limit:
      name: limit
      in: query
      schema: {type: integer, minimum: 1, maximum: 200, default: 50}
  responses:
    error:
      description: An error
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Error'}
    internal:
      description: "A bug in the server (code `internal`); the error is in its log, and the server goes on"
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Error'}
    target_not_utf8:
      description: "The request target is not valid UTF-8 (`bad_request`, `where`: target), as on any route"
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Error'}
    busy:
      description: "The database stayed locked past its busy timeout (code `busy`); try again after Retry-After"
      headers:
        Retry-After: {schema: {type: integer}, description: seconds}
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Error'}
    rate_limited:
      description: >
        `rate_limited`: this client address is over a per-address limit (or, for challenges,
        the account has its most bouts queued); `too_many_connections`: the address has its most
        connections open. Retry after the seconds given.
      headers:
        Retry-After: {schema: {type: integer}, description: seconds}
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Error'}
    unavailable:
      description: >
        `busy`: the replay queue is full (Retry-After: 5); `stopping`: the server is stopping
        (Retry-After: 30). Queued replays are answered this way on a graceful stop.
      headers:
        Retry-After: {schema: {type: integer}, description: seconds}
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Error'}
  # Every object the server sends is closed (additionalProperties: false) and
  # lists the fields it always sends as required; web/test/contract/ checks each
  # answer the tests receive against these. OpenAPI 3.0 cannot close an allOf,
  # so the *Detail schemas repeat the fields of the schema they extend, and a
  # nullable reference is anyOf the schema and null (3.0.3: nullable only
  # widens a `type` beside it).
  schemas:
    NullValue:
      description: JSON null (for a nullable reference)
      type: object
      nullable: true
      enum: [null]
    Error:
      type: object
      additionalProperties: false
      required: [error]
      properties:
        error:
          type: object
          additionalProperties: false
          required: [code, message]
          properties:
            code: {type: string, pattern: '^[a-z][a-z0-9_]*$', example: invalid_model}
            message: {type: string, minLength: 1, example: "Spring#1 (line 30): end 'b' refers to Mass#9, which does not exist"}
            where: {type: string, example: "Spring#1 (line 30)"}
            existing_id: {type: integer}
            retry_after: {type: integer, description: seconds}
    Account:
      type: object
      additionalProperties: false
      required: [id, name, created]
      properties:
        id: {type: integer}
        name: {type: string}
        created: {type: string, format: date-time}
        token: {type: string, description: "only in the answer to POST /api/accounts", example: "sst_0123...(64 hex)"}
        admin: {type: boolean, enum: [false], description: "only in the answer to GET /api/accounts/me"}
        models: {type: integer, description: "only in the answer to GET /api/accounts/me: its models"}
    Admin:
      type: object
      additionalProperties: false
      required: [admin]
      properties:
        admin: {type: boolean, enum: [true]}
    Owner:
      type: object
      additionalProperties: false
      required: [id, name]
      properties:
        id: {type: integer}
        name: {type: string}
    Model:
      type: object
      additionalProperties: false
      required: [id, name, owner, masses, springs, muscles, hash, created, retired, retired_at, rating, uncertainty,
                 deviation, volatility, facts, matches, wins, draws, losses, placement_remaining, rank,
                 parent_id]
      properties:
        id: {type: integer}
        name: {type: string}
        owner: {$ref: '#/components/schemas/Owner'}
        masses: {type: integer}
        springs: {type: integer}
        muscles: {type: integer}
        hash: {type: string, pattern: '^[0-9a-f]{32}$', description: "canonical content hash, 32 hex digits"}
        created: {type: string, format: date-time}
        retired: {type: boolean}
        retired_at: {type: string, format: date-time, nullable: true}
        rating: {type: number, description: "the fit's rating, Elo scale, mean 1500 (docs/ladder.md)"}
        uncertainty: {type: number, description: "one standard deviation of the rating (Laplace), rating points"}
        deviation: {type: number, description: alias of uncertainty}
        volatility: {type: number, description: unused since the fit replaced Glicko-2 (0)}
        facts: {type: integer, description: "pairings played, one match each"}
        matches: {type: integer, description: alias of facts}
        wins: {type: integer}
        draws: {type: integer}
        losses: {type: integer}
        placement_remaining: {type: integer, description: always 0 (a newcomer locates itself by bisection instead)}
        rank: {type: integer, nullable: true}
        parent_id: {type: integer, nullable: true, description: "the model this one was remixed from (POST /api/models?parent=ID), or null"}
    ModelDetail:
      description: "A Model (its fields repeated: OpenAPI 3.0 cannot close an allOf) with its recent bouts and matches"
      type: object
      additionalProperties: false
      required: [id, name, owner, masses, springs, muscles, hash, created, retired, retired_at, rating, uncertainty,
                 deviation, volatility, facts, matches, wins, draws, losses, placement_remaining, rank,
                 parent_id, recent_bouts, matches_history, family]
      properties:
        id: {type: integer}
        name: {type: string}
        owner: {$ref: '#/components/schemas/Owner'}
        masses: {type: integer}
        springs: {type: integer}
        muscles: {type: integer}
        hash: {type: string, pattern: '^[0-9a-f]{32}$', description: "canonical content hash, 32 hex digits"}
        created: {type: string, format: date-time}
        retired: {type: boolean}
        retired_at: {type: string, format: date-time, nullable: true}
        rating: {type: number}
        uncertainty: {type: number}
        deviation: {type: number}
        volatility: {type: number}
        facts: {type: integer}
        matches: {type: integer}
        wins: {type: integer}
        draws: {type: integer}
        losses: {type: integer}
        placement_remaining: {type: integer}
        rank: {type: integer, nullable: true}
        parent_id: {type: integer, nullable: true}
        recent_bouts:
          type: array
          items: {$ref: '#/components/schemas/Bout'}
        matches_history:
          type: array
          items: {$ref: '#/components/schemas/MatchSummary'}
        family: {$ref: '#/components/schemas/Family'}
    ModelLink:
      type: object
      additionalProperties: false
      required: [id, name]
      properties:
        id: {type: integer}
        name: {type: string}
    Family:
      type: object
      additionalProperties: false
      required: [parent, children]
      description: "Where a model was remixed from, and what was remixed from it"
      properties:
        parent:
          type: object
          nullable: true
          additionalProperties: false
          required: [id, name]
          properties:
            id: {type: integer}
            name: {type: string}
        children:
          type: array
          maxItems: 50
          description: "the 50 newest at most, newest first"
          items: {$ref: '#/components/schemas/ModelLink'}
    ValidModel:
      type: object
      additionalProperties: false
      required: [valid, name, masses, springs, muscles, hash, duplicate_of]
      properties:
        valid: {type: boolean, enum: [true]}
        name: {type: string, description: "the name in the file (may be empty)"}
        masses: {type: integer}
        springs: {type: integer}
        muscles: {type: integer}
        hash: {type: string, pattern: '^[0-9a-f]{32}$', description: "canonical content hash, 32 hex digits"}
        duplicate_of: {type: integer, nullable: true, description: the stored model with the same hash}
    InvalidModel:
      type: object
      additionalProperties: false
      required: [valid, error]
      properties:
        valid: {type: boolean, enum: [false]}
        error:
          type: object
          additionalProperties: false
          required: [code, message]
          properties:
            code: {type: string, enum: [invalid_model]}
            message: {type: string, example: "Spring#1 (line 30): end 'b' refers to Mass#9, which does not exist"}
            where: {type: string, description: "the loader's own location (Spring#7, line 12)", example: "Spring#1 (line 30)"}
    EvaluationLeg:
      type: object
      additionalProperties: false
      required: [side, score, winner, trajectory_hash]
      properties:
        side: {type: string, enum: [left, right], description: "the candidate's side"}
        score: {type: integer, description: "the left side's margin, as in a bout"}
        winner: {type: string, enum: [left, right, draw]}
        trajectory_hash: {type: string, description: 16 hex digits}
    EvaluationMatch:
      type: object
      additionalProperties: false
      required: [id, points, bouts]
      properties:
        id: {type: integer, description: "the opponent's model id"}
        points: {type: integer, description: "the candidate's match points (docs/ladder.md)"}
        bouts:
          type: array
          minItems: 2
          maxItems: 2
          items: {$ref: '#/components/schemas/EvaluationLeg'}
    EvaluationResult:
      type: object
      additionalProperties: false
      required: [candidate, hash, opponents]
      properties:
        candidate: {type: integer, description: index into the request's candidates}
        hash: {type: string, description: "canonical content hash, 32 hex digits"}
        opponents:
          type: array
          items: {$ref: '#/components/schemas/EvaluationMatch'}
    MatchSummary:
      type: object
      additionalProperties: false
      required: [id, kind, opponent, result, points, rating_before, rating_after, deviation_after, finished]
      properties:
        id: {type: integer}
        kind: {type: string, enum: [placement, ladder]}
        opponent: {type: integer}
        result: {type: string, enum: [win, draw, loss, none], description: "none: not played yet"}
        points: {type: integer, nullable: true, description: "this model's score margin over both legs; null until played"}
        rating_before: {type: number, nullable: true}
        rating_after: {type: number, nullable: true}
        deviation_after: {type: number, nullable: true}
        finished: {type: string, format: date-time, nullable: true}
    LadderEntry:
      type: object
      additionalProperties: false
      required: [rank, model, rating, uncertainty, facts, wins, draws, losses, provisional, stale_facts, deviation, matches]
      properties:
        rank: {type: integer}
        model:
          type: object
          additionalProperties: false
          required: [id, name, owner]
          properties:
            id: {type: integer}
            name: {type: string}
            owner: {$ref: '#/components/schemas/Owner'}
        rating: {type: number, description: "Elo scale, mean 1500"}
        uncertainty: {type: number, description: "one standard deviation, rating points"}
        facts: {type: integer}
        wins: {type: integer}
        draws: {type: integer}
        losses: {type: integer}
        provisional: {type: boolean, description: "fewer facts than --placement-matches (5)"}
        stale_facts: {type: integer, description: facts still from an older engine version}
        deviation: {type: number, description: alias of uncertainty}
        matches: {type: integer, description: alias of facts}
    LadderProgress:
      type: object
      additionalProperties: false
      required: [state, active_models, pairings_possible, pairings_played, pairings_stale, pairings_booked,
                 pairings_failed, pairings_wanted, round_robin_limit, budget, provisional_facts, draw_parameter,
                 ruleset, seconds, engine_version]
      properties:
        state: {type: string, enum: [busy, idle], description: "idle: nothing pending and nothing worth playing; the workers sleep"}
        active_models: {type: integer}
        pairings_possible: {type: integer, description: "n(n-1)/2 of the active models"}
        pairings_played: {type: integer, description: facts on the current engine version}
        pairings_stale: {type: integer, description: pairings whose only fact is from an older engine version}
        pairings_booked: {type: integer, description: matches pending}
        pairings_failed: {type: integer, description: "gave up after the retry limit; count as nothing"}
        pairings_wanted: {type: integer, description: "the matchmaker still wants these played (booked ones included)"}
        round_robin_limit: {type: integer, description: up to this many active models every pairing is played}
        budget: {type: integer, description: facts per model a larger ladder aims at}
        provisional_facts: {type: integer}
        draw_parameter: {type: number, description: "the fit's Davidson nu"}
        ruleset: {type: string}
        seconds: {type: integer}
        engine_version: {type: string}
    MatrixCell:
      type: object
      nullable: true
      additionalProperties: false
      required: [match, outcome, points, expected, stale]
      properties:
        match: {type: integer}
        outcome: {type: number, enum: [0, 0.5, 1], description: "for the row's model"}
        points: {type: integer, description: "the row model's match points"}
        expected: {type: number, description: "the fit's expected score of the row's model"}
        stale: {type: boolean}
    Fact:
      type: object
      additionalProperties: false
      required: [match, opponent, legs, points, outcome, expected, surprise, engine_version, stale, finished]
      properties:
        match: {type: integer}
        opponent:
          type: object
          additionalProperties: false
          required: [id, name, rating]
          properties:
            id: {type: integer}
            name: {type: string}
            rating: {type: number}
        legs:
          type: array
          items:
            type: object
            additionalProperties: false
            required: [bout, side, score]
            properties:
              bout: {type: integer}
              side: {type: string, enum: [left, right]}
              score: {type: integer, description: "the bout's score from this model's side"}
        points: {type: integer, description: "this model's match points"}
        outcome: {type: string, enum: [win, draw, loss]}
        expected: {type: number, description: "the fit's expected score (win 1, draw 0.5)"}
        surprise: {type: number, description: actual score minus expected}
        engine_version: {type: string}
        stale: {type: boolean}
        finished: {type: string, format: date-time}
    Side:
      type: object
      additionalProperties: false
      required: [id, name]
      properties:
        id: {type: integer}
        name: {type: string}
    Turn:
      type: object
      additionalProperties: false
      required: [flipped, inverted, mirrored]
      properties:
        flipped: {type: boolean}
        inverted: {type: boolean}
        mirrored: {type: boolean}
    Result:
      type: object
      additionalProperties: false
      required: [score, winner, frames, contact, trajectory_hash, left, right, tunnelled]
      properties:
        score: {type: integer, description: "> 0 the left model won by that much, < 0 the right"}
        winner: {type: string, enum: [left, right, draw]}
        frames: {type: integer}
        contact:
          type: object
          nullable: true
          additionalProperties: false
          required: [frame, x]
          properties:
            frame: {type: integer}
            x: {type: number}
        trajectory_hash: {type: string, pattern: '^[0-9a-f]{16}$', description: "XXH3-64 of every frame, 16 hex digits"}
        left: {$ref: '#/components/schemas/Turn'}
        right: {$ref: '#/components/schemas/Turn'}
        tunnelled: {type: integer}
    Bout:
      type: object
      additionalProperties: false
      required: [id, kind, match, leg, status, live, left, right, ruleset, seconds, directions, created, started,
                 finished, engine_version, result, error]
      properties:
        id: {type: integer}
        kind: {type: string, enum: [challenge, placement, ladder, league]}
        match: {type: integer, nullable: true}
        leg: {type: integer, nullable: true}
        status: {type: string, enum: [queued, running, done, failed]}
        live: {type: boolean, description: "broadcast at real-time pace; its result is withheld until the broadcast ends"}
        viewers: {type: integer, description: "only while it is being broadcast: WebSocket viewers watching it"}
        left: {$ref: '#/components/schemas/Side'}
        right: {$ref: '#/components/schemas/Side'}
        ruleset: {type: string, enum: [classic, arena]}
        seconds: {type: integer}
        directions:
          type: object
          additionalProperties: false
          required: [left, right]
          properties:
            left: {type: string, enum: [as-saved, inverted, mirrored, auto]}
            right: {type: string, enum: [as-saved, inverted, mirrored, auto]}
        created: {type: string, format: date-time}
        started: {type: string, format: date-time, nullable: true}
        finished: {type: string, format: date-time, nullable: true}
        engine_version: {type: string, nullable: true}
        result:
          description: "null until the bout is done (and while it is broadcast)"
          anyOf:
            - $ref: '#/components/schemas/Result'
            - $ref: '#/components/schemas/NullValue'
        error: {type: string, nullable: true}
    League:
      type: object
      description: One season of a league (docs/leagues.md)
      additionalProperties: false
      required: [id, name, owner, ruleset, seconds, start_at, round_interval, recurrence, max_entries, entry_count,
                 status, reason, season, series, previous, next, rounds, current_round, next_round_due, created,
                 started, finished, url]
      properties:
        id: {type: integer}
        name: {type: string}
        owner: {$ref: '#/components/schemas/Owner'}
        ruleset: {type: string, enum: [classic, arena]}
        seconds: {type: integer}
        start_at: {type: string, format: date-time}
        round_interval: {type: integer, description: seconds}
        recurrence: {type: string, enum: [none, daily, weekly]}
        max_entries: {type: integer}
        entry_count: {type: integer}
        status: {type: string, enum: [open, running, done, cancelled]}
        reason: {type: string, nullable: true, description: why the season was cancelled}
        season: {type: integer}
        series: {type: integer, description: id of the first season}
        previous: {type: integer, nullable: true}
        next: {type: integer, nullable: true}
        rounds: {type: integer, description: 0 until the season starts}
        current_round: {type: integer, description: the last round whose bouts exist}
        next_round_due: {type: string, format: date-time, nullable: true}
        created: {type: string, format: date-time}
        started: {type: string, format: date-time, nullable: true}
        finished: {type: string, format: date-time, nullable: true}
        url: {type: string}
    LeagueEntry:
      type: object
      additionalProperties: false
      required: [model, owner, entered, retired]
      properties:
        model: {$ref: '#/components/schemas/Side'}
        owner: {$ref: '#/components/schemas/Owner'}
        entered: {type: string, format: date-time}
        retired: {type: boolean}
        league: {type: integer, description: only in the answer to POST .../entries}
    LeagueDetail:
      description: "A League (its fields repeated: OpenAPI 3.0 cannot close an allOf) with its entries, schedule and standings"
      type: object
      additionalProperties: false
      required: [id, name, owner, ruleset, seconds, start_at, round_interval, recurrence, max_entries, entry_count,
                 status, reason, season, series, previous, next, rounds, current_round, next_round_due, created,
                 started, finished, url, entries, schedule, standings]
      properties:
        id: {type: integer}
        name: {type: string}
        owner: {$ref: '#/components/schemas/Owner'}
        ruleset: {type: string, enum: [classic, arena]}
        seconds: {type: integer}
        start_at: {type: string, format: date-time}
        round_interval: {type: integer}
        recurrence: {type: string, enum: [none, daily, weekly]}
        max_entries: {type: integer}
        entry_count: {type: integer}
        status: {type: string, enum: [open, running, done, cancelled]}
        reason: {type: string, nullable: true}
        season: {type: integer}
        series: {type: integer}
        previous: {type: integer, nullable: true}
        next: {type: integer, nullable: true}
        rounds: {type: integer}
        current_round: {type: integer}
        next_round_due: {type: string, format: date-time, nullable: true}
        created: {type: string, format: date-time}
        started: {type: string, format: date-time, nullable: true}
        finished: {type: string, format: date-time, nullable: true}
        url: {type: string}
        entries:
          type: array
          items: {$ref: '#/components/schemas/LeagueEntry'}
        schedule:
          type: array
          items:
            type: object
            additionalProperties: false
            required: [round, due, status, fixtures]
            properties:
              round: {type: integer}
              due: {type: string, format: date-time}
              status: {type: string, enum: [scheduled, playing, done]}
              fixtures:
                type: array
                items:
                  type: object
                  additionalProperties: false
                  required: [id, left, right, bout, status, result]
                  properties:
                    id: {type: integer}
                    left: {$ref: '#/components/schemas/Side'}
                    right: {$ref: '#/components/schemas/Side'}
                    bout: {type: integer, nullable: true}
                    status: {type: string, enum: [scheduled, queued, running, done, failed]}
                    result:
                      type: object
                      nullable: true
                      additionalProperties: false
                      required: [score, winner]
                      properties:
                        score: {type: integer, description: "left's points minus right's"}
                        winner: {type: string, enum: [left, right, draw]}
        standings:
          type: array
          items:
            type: object
            additionalProperties: false
            required: [rank, model, played, wins, draws, losses, points, head_to_head, sonneborn_berger, score_difference]
            properties:
              rank: {type: integer}
              model: {$ref: '#/components/schemas/Side'}
              played: {type: integer}
              wins: {type: integer}
              draws: {type: integer}
              losses: {type: integer}
              points: {type: integer, description: "3 a win, 1 a draw"}
              head_to_head: {type: integer}
              sonneborn_berger: {type: number}
              score_difference: {type: integer}
    # The JSON text messages of GET /api/bouts/{id}/live and GET /api/tv
    # (docs/live.md, "Messages"); the binary ones are replay-format messages.
    LiveMessage:
      description: "A WebSocket text message (docs/live.md): one of the Live* objects, told apart by `type`"
      oneOf:
        - $ref: '#/components/schemas/LiveWaiting'
        - $ref: '#/components/schemas/LiveBout'
        - $ref: '#/components/schemas/LiveSkipped'
        - $ref: '#/components/schemas/LiveResult'
        - $ref: '#/components/schemas/LiveIdle'
        - $ref: '#/components/schemas/LiveError'
      discriminator:
        propertyName: type
        mapping:
          waiting: '#/components/schemas/LiveWaiting'
          bout: '#/components/schemas/LiveBout'
          skipped: '#/components/schemas/LiveSkipped'
          result: '#/components/schemas/LiveResult'
          idle: '#/components/schemas/LiveIdle'
          error: '#/components/schemas/LiveError'
    LiveWaiting:
      description: "The bout is queued; frames follow when it starts"
      type: object
      additionalProperties: false
      required: [type, bout]
      properties:
        type: {type: string, enum: [waiting]}
        bout: {$ref: '#/components/schemas/Bout'}
    LiveBout:
      description: "Just before a bout's header; `bout.result` is null while it is live"
      type: object
      additionalProperties: false
      required: [type, mode, speed, viewers, bout]
      properties:
        type: {type: string, enum: [bout]}
        mode: {type: string, enum: [live, replay]}
        speed: {type: number, minimum: 0.25, maximum: 16}
        viewers: {type: integer, minimum: 1}
        channel: {type: string, enum: [tv], description: "only on the TV"}
        bout: {$ref: '#/components/schemas/Bout'}
    LiveSkipped:
      description: "Frames dropped for this slow viewer; the next binary message is a keyframe"
      type: object
      additionalProperties: false
      required: [type, from, to]
      properties:
        type: {type: string, enum: [skipped]}
        from: {type: integer, minimum: 0, description: the first frame dropped}
        to: {type: integer, minimum: 0, description: the last frame dropped}
    LiveResult:
      description: "After the trailer: the last message for a bout"
      type: object
      additionalProperties: false
      required: [type, bout]
      properties:
        type: {type: string, enum: [result]}
        bout: {$ref: '#/components/schemas/Bout'}
    LiveIdle:
      description: "TV only: nothing is being played"
      type: object
      additionalProperties: false
      required: [type]
      properties:
        type: {type: string, enum: [idle]}
    LiveError:
      description: "Before the server closes for a reason of its own"
      type: object
      additionalProperties: false
      required: [type, error]
      properties:
        type: {type: string, enum: [error]}
        error:
          type: object
          additionalProperties: false
          required: [code, message]
          properties:
            code: {type: string, pattern: '^[a-z][a-z0-9_]*$'}
            message: {type: string, minLength: 1}
paths:
  /healthz:
    get:
      summary: Liveness; 503 while the server stops
      responses:
        '200':
          description: Serving
          content:
            application/json:
              schema:
                type: object
                additionalProperties: false
                required: [status, version, queue, running, ruleset]
                properties:
                  status: {type: string, enum: [ok, stopping]}
                  version: {type: string}
                  queue: {type: integer}
                  running: {type: integer}
                  ruleset: {type: string}
        '503':
          description: "Stopping: the same body as 200, with status `stopping`"
          content:
            application/json:
              schema:
                type: object
                additionalProperties: false
                required: [status, version, queue, running, ruleset]
                properties:
                  status: {type: string, enum: [stopping]}
                  version: {type: string}
                  queue: {type: integer}
                  running: {type: integer}
                  ruleset: {type: string}
        '429':
          $ref: '#/components/responses/rate_limited'
        '431':
          description: "Request headers larger than 8 KiB (`headers_too_large`), as on any route"
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Error'}
        '500': {$ref: '#/components/responses/internal'}
  /metrics:
    get:
      summary: Prometheus text format
      responses:
        '200':
          description: "sodasumo_http_requests_total, sodasumo_http_request_duration_seconds, sodasumo_queue_depth, sodasumo_bouts_running, sodasumo_bouts_total, sodasumo_bout_seconds_total, sodasumo_bout_simulated_seconds_total, sodasumo_websocket_viewers"
          content:
            text/plain: {}
        '500': {$ref: '#/components/responses/internal'}
  /api/accounts:
    post:
      summary: Create an account; the token is shown once
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              additionalProperties: false
              required: [name]
              properties:
                name: {type: string, pattern: '^[A-Za-z0-9_.-]{1,32}$'}
      responses:
        '201':
          description: "Created: the account and its token (shown only here)"
          content:
            application/json:
              schema:
                allOf:
                  - $ref: '#/components/schemas/Account'
                  - required: [token]
        '400': {$ref: '#/components/responses/error'}
        '409': {$ref: '#/components/responses/error'}
        '429': {$ref: '#/components/responses/rate_limited'}
        '500': {$ref: '#/components/responses/internal'}
        '503': {$ref: '#/components/responses/busy'}
  /api/accounts/me:
    get:
      summary: The account the token belongs to
      security: [{bearer: []}]
      responses:
        '200':
          description: 'The account, with `admin: false` and its model count; or `{"admin":true}` for the admin token'
          content:
            application/json:
              schema:
                oneOf:
                  - allOf:
                      - $ref: '#/components/schemas/Account'
                      - required: [admin, models]
                  - $ref: '#/components/schemas/Admin'
        '401': {$ref: '#/components/responses/error'}
        '500': {$ref: '#/components/responses/internal'}
  /api/models:
    post:
      summary: Upload a model (the raw SodaConstructor XML as the body)
      security: [{bearer: []}]
      parameters:
        - name: name
          in: query
          description: "The model's name on the ladder; default the name in the file"
          schema: {type: string, maxLength: 64}
        - name: parent
          in: query
          description: "The model this one was remixed from; it must exist (else 404 at `where: parent`)"
          schema: {type: integer, minimum: 1}
      requestBody:
        required: true
        content:
          application/xml: {}
      responses:
        '201':
          description: Uploaded; placement matches are queued
          headers:
            Location: {schema: {type: string}}
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Model'}
        '400': {$ref: '#/components/responses/error'}
        '401': {$ref: '#/components/responses/error'}
        '403': {$ref: '#/components/responses/error'}
        '404': {$ref: '#/components/responses/error'}
        '409':
          description: "The same creature (canonical hash) is already uploaded; `existing_id` names it"
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Error'}
        '413': {$ref: '#/components/responses/error'}
        '422':
          description: "The file is not a valid model; `message` and `where` locate the problem"
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Error'}
        '429':
          description: "Over the account's upload quota, or the address's rate of costly requests"
          headers:
            Retry-After: {schema: {type: integer}}
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Error'}
        '500': {$ref: '#/components/responses/internal'}
        '503': {$ref: '#/components/responses/busy'}
    get:
      summary: "All models, oldest first"
      parameters:
        - $ref: '#/components/parameters/offset'
        - $ref: '#/components/parameters/limit'
        - name: owner
          in: query
          schema: {type: string}
      responses:
        '200':
          description: A page of models
          content:
            application/json:
              schema:
                type: object
                additionalProperties: false
                required: [models, total, offset, limit]
                properties:
                  models:
                    type: array
                    items: {$ref: '#/components/schemas/Model'}
                  total: {type: integer}
                  offset: {type: integer}
                  limit: {type: integer}
        '400': {$ref: '#/components/responses/error'}
        '404': {$ref: '#/components/responses/error'}
        '500': {$ref: '#/components/responses/internal'}
  /api/models/import:
    post:
      summary: "Import a model by URL: the server fetches the file, then checks and stores it as an upload"
      description: |
        Off unless the operator lists hosts with --import-hosts (docs/server.md, "Import by URL").
        The server fetches the URL (http or https, at most 3 redirects, 1 MiB, --import-timeout
        seconds for all of it) from allowed hosts whose every address is public, then applies the
        checks of POST /api/models. Each refusal has its own `code`; the tables in docs/server.md
        list them. Counts as a costly request and as an upload for the quota.
      security: [{bearer: []}]
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              description: "Exactly one of `url` and `ref`."
              properties:
                url:
                  type: string
                  maxLength: 2048
                  description: "An absolute http:// or https:// URL, without user:password@"
                  example: "https://example.org/models/walker.xml"
                ref:
                  type: string
                  pattern: '^[A-Za-z0-9._-]{1,64}/[A-Za-z0-9._-]{1,64}$'
                  description: "user/model, expanded by the server's --import-url-template"
                  example: "alice/walker"
                name:
                  type: string
                  minLength: 1
                  maxLength: 64
                  description: "The model's name on the ladder; default the name in the file, else the URL's file name"
                parent: {type: integer, minimum: 1, description: "the model this one is remixed from"}
      responses:
        '201':
          description: "Imported; as the answer to POST /api/models"
          headers:
            Location: {schema: {type: string}}
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Model'}
        '400':
          description: "bad_parameter (the body), import_bad_url or import_bad_ref"
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Error'}
        '401': {$ref: '#/components/responses/error'}
        '403':
          description: "forbidden (the admin token), import_disabled, import_host_not_allowed (`where` is url or redirect N) or import_address_forbidden"
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Error'}
        '409':
          description: "duplicate_model: the same creature is already uploaded; `existing_id` names it"
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Error'}
        '413':
          description: "import_too_large: the file is larger than 1 MiB"
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Error'}
        '415':
          description: "import_not_xml: an HTML page, or a type or content that is not XML"
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Error'}
        '422':
          description: "invalid_model (`message` and `where` locate the problem, as for an upload) or import_too_many_redirects"
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Error'}
        '424':
          description: "The remote host failed: import_unreachable, import_tls_failed, import_upstream_status or import_timeout"
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Error'}
        '429':
          description: "Over the account's upload quota, or the address's rate of costly requests"
          headers:
            Retry-After: {schema: {type: integer}}
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Error'}
        '500': {$ref: '#/components/responses/internal'}
        '503':
          description: "import_busy (--import-concurrency imports under way), stopping, or busy (the database)"
          headers:
            Retry-After: {schema: {type: integer}}
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Error'}
  /api/models/validate:
    post:
      summary: "Check a model file: its counts, hash and duplicate, or the loader's located error"
      description: >
        Parsing only; no token. An invalid model is a 200 with `valid: false` (the editor shows the
        element at `where`). No natural direction: POST /api/preview gives it.
      requestBody:
        required: true
        content:
          application/xml: {}
      responses:
        '200':
          description: "What the loader thinks of the file"
          content:
            application/json:
              schema:
                oneOf:
                  - $ref: '#/components/schemas/ValidModel'
                  - $ref: '#/components/schemas/InvalidModel'
        '400': {$ref: '#/components/responses/error'}
        '413': {$ref: '#/components/responses/error'}
        '429': {$ref: '#/components/responses/rate_limited'}
        '500': {$ref: '#/components/responses/internal'}
  /api/preview:
    post:
      summary: "Play a model (its XML as the body, or model=ID) without storing anything, and answer the replay"
      description: >
        On the preview threads (docs/server.md, "Previews and evaluations"). Without an opponent
        the right side is an empty model (0 masses): the model walks alone, and the trailer's
        score and winner mean nothing. Without a token the limit is per address, with one per
        account.
      security: [{}, {bearer: []}]
      parameters:
        - name: model
          in: query
          description: "A stored model to preview (then no body)"
          schema: {type: integer, minimum: 1}
        - name: opponent
          in: query
          description: "A stored model to meet; none: a solo walk"
          schema: {type: integer, minimum: 1}
        - name: ruleset
          in: query
          schema: {type: string, enum: [classic, arena], default: arena}
        - name: seconds
          in: query
          schema: {type: integer, minimum: 1, maximum: 20, default: 10}
        - name: left
          in: query
          description: "The previewed model's direction; default as-saved alone, auto with an opponent"
          schema: {type: string, enum: [as-saved, inverted, mirrored, auto]}
        - name: right
          in: query
          schema: {type: string, enum: [as-saved, inverted, mirrored, auto], default: auto}
      requestBody:
        required: false
        content:
          application/xml: {}
      responses:
        '200':
          description: "The replay, as GET /api/bouts/{id}/replay answers it (docs/replay-format.md)"
          headers:
            X-Soda-Distance:
              description: "The previewed model's centroid x after the last frame less its x when placed, alone and as saved under the same rules and seconds; engine units, + is right"
              schema: {type: number}
            X-Soda-Natural-Direction:
              description: "Where the model walks alone (the 60 s classic solo run that auto uses)"
              schema: {type: string, enum: [right, left]}
          content:
            application/vnd.sodasumo.replay: {}
        '400': {$ref: '#/components/responses/error'}
        '401': {$ref: '#/components/responses/error'}
        '404': {$ref: '#/components/responses/error'}
        '413': {$ref: '#/components/responses/error'}
        '422':
          description: The file is not a valid model; `message` and `where` locate the problem
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Error'}
        '429': {$ref: '#/components/responses/rate_limited'}
        '500': {$ref: '#/components/responses/internal'}
        '503':
          description: "`busy`: the preview queue is full (Retry-After: 5); `stopping`: the server is stopping (Retry-After: 30)"
          headers:
            Retry-After: {schema: {type: integer}, description: seconds}
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Error'}
  /api/evaluate:
    post:
      summary: "Score candidate models (not stored) in matches against stored models"
      description: >
        Each candidate meets each opponent in a match as the ladder plays one (two legs, automatic
        directions), on the evaluation threads at a lower priority than the bout workers. Nothing
        is stored. Limited per account.
      security: [{bearer: []}]
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              required: [candidates, opponents]
              properties:
                candidates:
                  type: array
                  minItems: 1
                  maxItems: 16
                  items: {type: string, description: a model file (XML text)}
                opponents:
                  type: array
                  minItems: 1
                  maxItems: 16
                  items: {type: integer, minimum: 1}
                ruleset: {type: string, enum: [classic, arena], default: arena}
                seconds: {type: integer, minimum: 1, maximum: 60, default: 20}
      responses:
        '200':
          description: "Per candidate, per opponent: the match points and both legs"
          content:
            application/json:
              schema:
                type: object
                additionalProperties: false
                required: [results, points]
                properties:
                  results:
                    type: array
                    items: {$ref: '#/components/schemas/EvaluationResult'}
                  points:
                    type: array
                    description: total match points per candidate
                    items: {type: integer}
        '400': {$ref: '#/components/responses/error'}
        '401': {$ref: '#/components/responses/error'}
        '404': {$ref: '#/components/responses/error'}
        '413': {$ref: '#/components/responses/error'}
        '422':
          description: "A candidate is not a valid model; `where` is `candidates[i]: ` and the loader's location"
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Error'}
        '429': {$ref: '#/components/responses/rate_limited'}
        '500': {$ref: '#/components/responses/internal'}
        '503':
          description: "`busy`: the evaluation queue is full; `stopping`: the server is stopping (Retry-After: 30)"
          headers:
            Retry-After: {schema: {type: integer}, description: seconds}
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Error'}
  /api/models/{id}:
    get:
      summary: A model with its recent bouts and rating history
      parameters: [{$ref: '#/components/parameters/id'}]
      responses:
        '200':
          description: The model
          content:
            application/json:
              schema: {$ref: '#/components/schemas/ModelDetail'}
        '400': {$ref: '#/components/responses/target_not_utf8'}
        '404': {$ref: '#/components/responses/error'}
        '500': {$ref: '#/components/responses/internal'}
  /api/models/{id}/xml:
    get:
      summary: "The uploaded file, byte for byte"
      parameters: [{$ref: '#/components/parameters/id'}]
      responses:
        '200':
          description: SodaConstructor XML
          content:
            application/xml: {}
        '404': {$ref: '#/components/responses/error'}
        '500': {$ref: '#/components/responses/internal'}
  /api/models/{id}/retire:
    post:
      summary: Take a model off the ladder (its owner or the admin); its history stays
      security: [{bearer: []}]
      parameters: [{$ref: '#/components/parameters/id'}]
      responses:
        '200':
          description: The retired model
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Model'}
        '401': {$ref: '#/components/responses/error'}
        '403': {$ref: '#/components/responses/error'}
        '404': {$ref: '#/components/responses/error'}
        '500': {$ref: '#/components/responses/internal'}
        '503': {$ref: '#/components/responses/busy'}
  /api/ladder:
    get:
      summary: "Active models by rating (then lower deviation, then id)"
      parameters:
        - $ref: '#/components/parameters/offset'
        - $ref: '#/components/parameters/limit'
        - name: q
          in: query
          description: "Only the rows whose model name or owner name holds this text, ignoring ASCII case; `total` counts them and each keeps its rank"
          schema: {type: string, maxLength: 64}
      responses:
        '200':
          description: A page of the ladder
          content:
            application/json:
              schema:
                type: object
                additionalProperties: false
                required: [ladder, total, offset, limit, generation, progress]
                properties:
                  ladder:
                    type: array
                    items: {$ref: '#/components/schemas/LadderEntry'}
                  total: {type: integer}
                  offset: {type: integer}
                  limit: {type: integer}
                  generation: {type: integer, description: changes whenever the ladder does}
                  progress: {$ref: '#/components/schemas/LadderProgress'}
        '400': {$ref: '#/components/responses/error'}
        '404':
          description: "Code `worker_node`: this process runs with --role worker, which answers only /healthz and /metrics (every route but those two answers so there; docs/scale.md)"
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Error'}
        '500': {$ref: '#/components/responses/internal'}
  /api/ladder/progress:
    get:
      summary: "The ladder's progress (pairings played, wanted, idle or busy)"
      responses:
        '200':
          description: Progress
          content:
            application/json:
              schema: {$ref: '#/components/schemas/LadderProgress'}
  /api/ladder/matrix:
    get:
      summary: "The head-to-head of the top N of the ladder, in ladder order"
      parameters:
        - name: top
          in: query
          schema: {type: integer, minimum: 2, maximum: 64, default: 16}
      responses:
        '200':
          description: "cells[i][j]: row model i against column model j, from i's side; null when unplayed or i == j"
          content:
            application/json:
              schema:
                type: object
                additionalProperties: false
                required: [models, cells]
                properties:
                  models:
                    type: array
                    items:
                      type: object
                      additionalProperties: false
                      required: [id, name, rating, uncertainty]
                      properties:
                        id: {type: integer}
                        name: {type: string}
                        rating: {type: number}
                        uncertainty: {type: number}
                  cells:
                    type: array
                    items:
                      type: array
                      items: {$ref: '#/components/schemas/MatrixCell'}
        '400': {$ref: '#/components/responses/error'}
  /api/models/{id}/facts:
    get:
      summary: "A model's facts (newest first), best wins, worst losses, and rating history"
      parameters: [{$ref: '#/components/parameters/id'}]
      responses:
        '200':
          description: Its facts
          content:
            application/json:
              schema:
                type: object
                additionalProperties: false
                required: [model, facts, best_wins, worst_losses, history]
                properties:
                  model:
                    type: object
                    additionalProperties: false
                    required: [id, name, rating, uncertainty, facts]
                    properties:
                      id: {type: integer}
                      name: {type: string}
                      rating: {type: number}
                      uncertainty: {type: number}
                      facts: {type: integer}
                  facts:
                    type: array
                    items: {$ref: '#/components/schemas/Fact'}
                  best_wins:
                    type: array
                    description: up to 5 wins over the highest-rated opponents
                    items: {$ref: '#/components/schemas/Fact'}
                  worst_losses:
                    type: array
                    description: up to 5 losses to the lowest-rated opponents
                    items: {$ref: '#/components/schemas/Fact'}
                  history:
                    type: array
                    description: "its rating right after each of its facts was fitted, oldest first"
                    items:
                      type: object
                      additionalProperties: false
                      required: [match, finished, rating, uncertainty]
                      properties:
                        match: {type: integer}
                        finished: {type: string, format: date-time}
                        rating: {type: number}
                        uncertainty: {type: number}
        '404': {$ref: '#/components/responses/error'}
  /api/bouts:
    post:
      summary: Ask for an unrated bout between two models
      security: [{bearer: []}]
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              additionalProperties: false
              required: [left, right]
              properties:
                left: {type: integer}
                right: {type: integer}
                ruleset: {type: string, enum: [classic, arena], description: default the server's}
                seconds: {type: integer, minimum: 1, maximum: 600, default: 60}
                directions:
                  type: object
                  additionalProperties: false
                  properties:
                    left: {type: string, enum: [as-saved, inverted, mirrored, auto], default: auto}
                    right: {type: string, enum: [as-saved, inverted, mirrored, auto], default: auto}
                live: {type: boolean, default: false, description: "broadcast it at real-time pace on /api/bouts/{id}/live (docs/live.md)"}
      responses:
        '202':
          description: Queued
          headers:
            Location: {schema: {type: string}}
          content:
            application/json:
              schema:
                type: object
                additionalProperties: false
                required: [id, status, url]
                properties:
                  id: {type: integer}
                  status: {type: string, enum: [queued]}
                  url: {type: string}
        '400': {$ref: '#/components/responses/error'}
        '401': {$ref: '#/components/responses/error'}
        '404': {$ref: '#/components/responses/error'}
        '409': {$ref: '#/components/responses/error'}
        '429': {$ref: '#/components/responses/rate_limited'}
        '500': {$ref: '#/components/responses/internal'}
        '503': {$ref: '#/components/responses/busy'}
    get:
      summary: "Recent bouts, newest first"
      parameters:
        - name: model
          in: query
          schema: {type: integer}
        - $ref: '#/components/parameters/offset'
        - $ref: '#/components/parameters/limit'
      responses:
        '200':
          description: Bouts
          content:
            application/json:
              schema:
                type: object
                additionalProperties: false
                required: [bouts]
                properties:
                  bouts:
                    type: array
                    items: {$ref: '#/components/schemas/Bout'}
        '400': {$ref: '#/components/responses/error'}
        '500': {$ref: '#/components/responses/internal'}
  /api/bouts/{id}:
    get:
      summary: "A bout and, once done, its result"
      parameters: [{$ref: '#/components/parameters/id'}]
      responses:
        '200':
          description: The bout
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Bout'}
        '400': {$ref: '#/components/responses/target_not_utf8'}
        '404': {$ref: '#/components/responses/error'}
        '500': {$ref: '#/components/responses/internal'}
  /api/bouts/{id}/replay:
    get:
      summary: "The bout's replay (docs/replay-format.md), played again and checked against its hash"
      description: >
        Computed on the replay threads, below the bout workers' priority; concurrent requests for
        one bout share one computation (docs/server.md, "Limits and budgets").
      parameters: [{$ref: '#/components/parameters/id'}]
      responses:
        '200':
          description: Replay bytes
          content:
            application/vnd.sodasumo.replay: {}
        '404': {$ref: '#/components/responses/error'}
        '409': {$ref: '#/components/responses/error'}
        '429': {$ref: '#/components/responses/rate_limited'}
        '500':
          description: "`replay_mismatch`, `replay_too_large` (larger than --replay-cache-mb), `internal`"
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Error'}
        '503': {$ref: '#/components/responses/unavailable'}
  /api/bouts/{id}/live:
    get:
      summary: "WebSocket: the bout live, or as a replay once finished (messages in docs/live.md)"
      description: >
        Send Upgrade: websocket. Binary messages are replay-format messages (header, records,
        trailer); text messages are JSON control messages (waiting, bout, skipped, result, error).
        A bout that is being broadcast shows status running and result null everywhere until its
        broadcast ends. Only the bout's requester (or the admin) turns a queued bout live by
        watching it; to be known, a client sends `Authorization: Bearer <token>`, or, from a
        browser, offers the subprotocols `sodasumo` and `sodasumo.bearer.<token>` (the server
        answers `sodasumo`). Anyone else waits and gets the replay.
      parameters:
        - {$ref: '#/components/parameters/id'}
        - name: speed
          in: query
          description: playback speed of a finished bout
          schema: {type: number, minimum: 0.25, maximum: 16, default: 1}
      responses:
        '101': {description: Switching to the WebSocket protocol}
        '400': {$ref: '#/components/responses/error'}
        '404': {$ref: '#/components/responses/error'}
        '426': {$ref: '#/components/responses/error'}
        '429': {$ref: '#/components/responses/rate_limited'}
        '503': {$ref: '#/components/responses/error'}
        '500': {$ref: '#/components/responses/internal'}
  /api/tv:
    get:
      summary: "WebSocket: the TV channel, one bout after another (docs/live.md)"
      responses:
        '101': {description: Switching to the WebSocket protocol}
        '426': {$ref: '#/components/responses/error'}
        '429': {$ref: '#/components/responses/rate_limited'}
        '503': {$ref: '#/components/responses/error'}
        '500': {$ref: '#/components/responses/internal'}
  /api/leagues:
    post:
      summary: Create a league season (a double round robin); limits in docs/leagues.md
      security: [{bearer: []}]
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              additionalProperties: false
              required: [name, start_at]
              properties:
                name: {type: string, minLength: 1, maxLength: 64}
                ruleset: {type: string, enum: [classic, arena], description: default the server's}
                seconds: {type: integer, minimum: 1, maximum: 300, default: 60}
                start_at: {type: string, format: date-time, description: "ISO 8601 UTC, not in the past (60 s grace), at most a year ahead"}
                round_interval: {type: integer, description: "seconds, from --min-round-interval to 604800; default 3600 or the minimum if larger"}
                recurrence: {type: string, enum: [none, daily, weekly], default: none}
                max_entries: {type: integer, minimum: 2, maximum: 64, default: 16}
      responses:
        '201':
          description: Created
          headers:
            Location: {schema: {type: string}}
          content:
            application/json:
              schema: {$ref: '#/components/schemas/League'}
        '400': {$ref: '#/components/responses/error'}
        '401': {$ref: '#/components/responses/error'}
        '403': {$ref: '#/components/responses/error'}
        '409': {$ref: '#/components/responses/error'}
        '429': {$ref: '#/components/responses/rate_limited'}
        '500': {$ref: '#/components/responses/internal'}
        '503': {$ref: '#/components/responses/busy'}
    get:
      summary: "League seasons, newest first"
      parameters:
        - name: status
          in: query
          schema: {type: string, enum: [open, running, done, cancelled]}
        - $ref: '#/components/parameters/offset'
        - $ref: '#/components/parameters/limit'
      responses:
        '200':
          description: A page of seasons
          content:
            application/json:
              schema:
                type: object
                additionalProperties: false
                required: [leagues, total, offset, limit]
                properties:
                  leagues:
                    type: array
                    items: {$ref: '#/components/schemas/League'}
                  total: {type: integer}
                  offset: {type: integer}
                  limit: {type: integer}
        '400': {$ref: '#/components/responses/error'}
        '500': {$ref: '#/components/responses/internal'}
  /api/leagues/{id}:
    get:
      summary: "A season with its entries, schedule, fixtures and standings"
      parameters: [{$ref: '#/components/parameters/id'}]
      responses:
        '200':
          description: The season
          content:
            application/json:
              schema: {$ref: '#/components/schemas/LeagueDetail'}
        '400': {$ref: '#/components/responses/target_not_utf8'}
        '404': {$ref: '#/components/responses/error'}
        '500': {$ref: '#/components/responses/internal'}
  /api/leagues/{id}/entries:
    post:
      summary: Enter one of your models before the season starts
      security: [{bearer: []}]
      parameters: [{$ref: '#/components/parameters/id'}]
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              additionalProperties: false
              required: [model_id]
              properties:
                model_id: {type: integer}
      responses:
        '201':
          description: Entered
          content:
            application/json:
              schema:
                allOf:
                  - $ref: '#/components/schemas/LeagueEntry'
                  - required: [league]
        '400': {$ref: '#/components/responses/error'}
        '401': {$ref: '#/components/responses/error'}
        '403': {$ref: '#/components/responses/error'}
        '404': {$ref: '#/components/responses/error'}
        '409': {$ref: '#/components/responses/error'}
        '429': {$ref: '#/components/responses/rate_limited'}
        '500': {$ref: '#/components/responses/internal'}
        '503': {$ref: '#/components/responses/busy'}
  /api/openapi.yaml:
    get:
      summary: "This document, as the server was built with it"
      responses:
        '200':
          description: OpenAPI 3.0 YAML
          content:
            application/yaml: {}
        '500': {$ref: '#/components/responses/internal'}
