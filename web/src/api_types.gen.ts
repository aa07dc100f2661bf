// Generated from server/openapi.json by scripts/gen_api_types.mjs (npm run gen:api). Do not edit.
export interface paths {
    "/healthz": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /** Liveness and versions */
        get: operations["health"];
        put?: never;
        post?: never;
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/openapi.json": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /** This document */
        get: operations["openapi"];
        put?: never;
        post?: never;
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/scenarios": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /** Scenarios (object models) that tasks can run */
        get: operations["listScenarios"];
        put?: never;
        post?: never;
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/planners": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /** Planners and belief filters by name */
        get: operations["listPlanners"];
        put?: never;
        post?: never;
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/tasks": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /** Tasks of this server run, newest first */
        get: operations["listTasks"];
        put?: never;
        /** Start a task (queued, run off the I/O threads) */
        post: operations["createTask"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/tasks/{id}": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /** One task */
        get: operations["getTask"];
        put?: never;
        post?: never;
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/tasks/{id}:cancel": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Cancel a task
         * @description A queued task is cancelled at once (200); a running one is asked to stop (202) and ends CANCELLED.
         */
        post: operations["cancelTask"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/experiments": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /** Stored experiments, newest first, paged: each with its findings once ended */
        get: operations["listExperiments"];
        put?: never;
        post?: never;
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/experiments/{id}": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /** One experiment: its parameters, status, findings and how many trials it stored */
        get: operations["getExperiment"];
        put?: never;
        post?: never;
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/sweeps": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /** Stored sweeps (aspectlab sweep), newest first: each task's state counted */
        get: operations["listSweeps"];
        put?: never;
        post?: never;
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/sweeps/{id}": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /** One sweep: each task's state (the store's shard and, on Slurm, the queue) and each experiment with its shards merged */
        get: operations["getSweep"];
        put?: never;
        post?: never;
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/trials": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /** Stored trials, newest first, paged */
        get: operations["listTrials"];
        put?: never;
        post?: never;
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/trials/{id}": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /** One trial with its result once ended */
        get: operations["getTrial"];
        put?: never;
        post?: never;
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/trials/{id}/steps": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /** A trial's steps in order */
        get: operations["getTrialSteps"];
        put?: never;
        post?: never;
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/trials/{id}/messages": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /** A stored trial's messages on the live channels (/belief, /plan/trace, /atg; /camera and /scene for a sim task's frames), for replay and MCAP export */
        get: operations["getTrialMessages"];
        put?: never;
        post?: never;
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/models": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /** Stored model versions (immutable) */
        get: operations["listModels"];
        put?: never;
        post?: never;
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/models/{id}": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /** One model version with its body */
        get: operations["getModel"];
        put?: never;
        post?: never;
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/models/{id}/atg": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /** The Aspect Transition Graph of one object of a model (Sec. 3.2): aspects as nodes with their program states, actions as edges weighted by P(x'|x,a) */
        get: operations["getModelAtg"];
        put?: never;
        post?: never;
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
}
export type webhooks = Record<string, never>;
export interface components {
    schemas: {
        Problem: {
            type?: string;
            status: number;
            title: string;
            detail: string;
            instance?: string;
            /** @description JSON pointer of the offending field */
            pointer?: string;
            /** @enum {string} */
            code: "malformed_json" | "unsupported_media_type" | "unknown_field" | "missing_field" | "wrong_type" | "invalid_value" | "unknown_kind" | "unknown_scenario" | "unknown_planner" | "unknown_filter" | "unknown_object" | "unknown_world" | "no_scene" | "unknown_experiment" | "unknown_parameter" | "invalid_parameter" | "invalid_page_token" | "not_found" | "method_not_allowed" | "payload_too_large" | "bad_request" | "task_not_cancellable" | "queue_full" | "missing_host" | "interrupted" | "unknown_model" | "misdirected_request" | "origin_not_allowed" | "internal_error" | "unauthorized";
        };
        Health: {
            /** @constant */
            status: "ok";
            version?: string;
            schema_version?: number;
            scenarios?: string[];
        };
        ScenarioList: {
            scenarios: {
                name: string;
                description: string;
                model_id: number;
                objects: string[];
                actions: {
                    name: string;
                    /** @enum {unknown} */
                    kind: "visual" | "manual";
                }[];
                aspects: number;
                /** @description worlds its trials can run in: sim when data/scenes has a scene of the same name */
                worlds: ("model" | "sim")[];
            }[];
        };
        PlannerList: {
            planners: components["schemas"]["NamedEntry"][];
            filters: components["schemas"]["NamedEntry"][];
        };
        NamedEntry: {
            name: string;
            description: string;
        };
        RecognizeRequest: {
            /**
             * @description discriminator enum property added by openapi-typescript
             * @enum {string}
             */
            kind: "RecognizeRequest";
            /** @example two-boxes */
            scenario: string;
            /**
             * @description mi chooses by the information about the object of the best two actions (up to 3 when two tell nothing); mi-state the same over the whole state; mi-greedy is the dissertation's one-step planner; pomdp solves the recognition POMDP (reward Eq. 5.5) once per model version (cached in the store), pomdp-tuned the same with +10/-100/-0.5 rewards
             * @default mi
             * @enum {string}
             */
            planner: "mi" | "mi-greedy" | "mi-state" | "random" | "pomdp" | "pomdp-tuned";
            /**
             * @default bayes
             * @enum {string}
             */
            filter: "bayes" | "exact" | "particles";
            /**
             * @description model samples the object model; sim runs physics, the robot and the camera in the scenario's scene (data/scenes/<scenario>.json)
             * @default model
             * @enum {string}
             */
            world: "model" | "sim";
            /** @description the object presented; drawn from the seed when absent */
            object?: string;
            /** @description root seed; drawn at random when absent */
            seed?: number;
            /** @default 20 */
            max_actions: number;
            /** @default 0.99 */
            threshold: number;
            /**
             * @description pause after each step, to watch it live
             * @default 0
             */
            step_delay_ms: number;
            /**
             * @description sim world: /camera and /scene frames per simulated second; 0 sends none
             * @default 10
             */
            frame_rate: number;
            /**
             * @description sim world: 1 paces physics to the wall clock so a person can watch; 0 runs as fast as it can; between 0 and 0.01 is refused
             * @default 1
             */
            real_time_factor: number;
            /**
             * @description the belief filter by its other name: exact (bayes) or particles
             * @enum {string}
             */
            belief?: "exact" | "particles";
        };
        /** @enum {unknown} */
        TaskStatus: "QUEUED" | "RUNNING" | "SUCCEEDED" | "FAILED" | "CANCELLED";
        Task: {
            id: number;
            kind: string;
            status: components["schemas"]["TaskStatus"];
            trial_id: number | null;
            request: Record<string, unknown>;
            /** @description how far the task is: step and max_actions; phase and solver bounds while a POMDP is solved; an experiment's condition and trials done */
            progress: {
                step?: number;
                max_actions?: number;
                phase?: string;
                solver?: {
                    time_s: number;
                    lower: number;
                    upper: number;
                    alpha_vectors: number;
                };
            };
            error: null | components["schemas"]["Problem"];
            created_at: string;
            started_at: string | null;
            ended_at: string | null;
            links: {
                self: string;
                trial?: string;
            };
            /** @description an experiment task's findings (null for recognize tasks, whose result is the trial's) */
            result: unknown;
        };
        TaskList: {
            tasks: components["schemas"]["Task"][];
        };
        /** @enum {unknown} */
        RunStatus: "RUNNING" | "SUCCEEDED" | "FAILED" | "CANCELLED";
        /** @description null while the trial runs; a recognition or goal episode's result, or another experiment's (SEARCHTRACK's) own fields */
        TrialResult: components["schemas"]["RecognitionResult"] | Record<string, unknown> | null;
        Trial: {
            id: number;
            experiment_id: number | null;
            model_id: number | null;
            scenario: string;
            planner: string;
            parameters: Record<string, unknown>;
            root_seed: number;
            /** @description root_seed in decimal, exact for clients whose JSON numbers are doubles */
            root_seed_text: string;
            git_version: string;
            host: string;
            status: components["schemas"]["RunStatus"];
            status_detail: string | null;
            started_at: string;
            ended_at: string | null;
            result: components["schemas"]["TrialResult"];
            steps: number;
            links: {
                self: string;
                steps: string;
                messages: string;
            };
        };
        TrialPage: {
            trials: components["schemas"]["Trial"][];
            next_page_token: string | null;
        };
        Step: {
            index: number;
            /** @description the program executed, RECOGNIZE-<object> on a pomdp planner's closing step, null at step 0 */
            action: string | null;
            /** @description the planner's score of each candidate: MI in bits (mi), the lookahead value Q(b,a) (pomdp, RECOGNIZE actions included) */
            scores: {
                [key: string]: number | null;
            };
            observation: {
                [key: string]: "+" | "-";
            };
            observation_explained: boolean;
            belief: {
                objects: {
                    [key: string]: number;
                };
                aspects: {
                    [key: string]: number;
                };
            };
            entropy: {
                object_bits: number;
                state_bits: number;
            };
            true_aspect: string;
            /** @description where perception put the object on the table (m, world x and y): the sim world measures it from the fiducials it detects */
            measured_xy?: number[];
            /** @description the particle filter's estimate of the object's position (m), once a position was measured */
            pose?: {
                mean_xy: number[];
                sd_xy: number[];
            };
            /** @description the filter's belief over aspects after predicting the action, before the observation corrected it (Eq. 4.1): where the action was expected to lead; absent at step 0 and on a recognising step */
            predicted_aspects?: {
                [key: string]: number;
            };
            /** @description the world's clock at this step, in simulated seconds since the trial began; absent in the model world, which has no clock */
            world_time_s?: number;
        };
        StepList: {
            trial_id: number;
            steps: components["schemas"]["Step"][];
        };
        ModelSummary: {
            id: number;
            name: string;
            version: number;
            source: string;
            created_at: string;
        };
        ModelList: {
            models: components["schemas"]["ModelSummary"][];
        };
        /** @description a stored model version: its summary and the model document */
        ModelVersion: {
            id: number;
            name: string;
            version: number;
            source: string;
            created_at: string;
            /** @description the aspectlab.model/1 document */
            model: Record<string, unknown>;
        };
        ExperimentTaskRequest: {
            /**
             * @description goal program state: PROGRAM[=+|-], tagK for TRACK-tagK
             * @default tag4
             */
            goal: string;
            /** @constant */
            kind: "experiment";
            /**
             * @description action budget per trial
             * @default 30
             */
            max_actions: number;
            /**
             * @description the object model: a file, a name under data/models, a stored model id or stored:NAME (its newest version; with a store); over REST a name or an id only
             * @default two-boxes
             */
            model: string;
            /** @constant */
            name: "box-goal";
            /**
             * @description the object presented (the box that has the goal face)
             * @default box1
             */
            object: string;
            /**
             * @description the planner
             * @default pomdp
             * @enum {string}
             */
            planner: "mi" | "mi-state" | "mi-greedy" | "random" | "pomdp" | "pomdp-tuned";
            /**
             * @description where the object is presented: a placement region of the scene (e.g. far), a comma list (trial i in the (i mod n)-th), or any; the belief starts from the model's prior for it
             * @default far,near
             */
            presented: string;
            /**
             * @description the sim world's scene: a name under data/scenes or a file
             * @default two-boxes
             */
            scene: string;
            /**
             * @description root seed; trial i uses a seed derived from it
             * @default 1
             */
            seed: number;
            /**
             * @description number of trials
             * @default 100
             */
            trials: number;
            /**
             * @description model (sample the object model) | sim (physics, robot, camera)
             * @default model
             * @enum {string}
             */
            world: "model" | "sim";
        } | {
            /**
             * @description belief filter (exact is bayes by its other name)
             * @default bayes
             * @enum {string}
             */
            filter: "bayes" | "particles" | "exact";
            /** @constant */
            kind: "experiment";
            /**
             * @description action budget per trial
             * @default 20
             */
            max_actions: number;
            /**
             * @description the object model: a file, a name under data/models, a stored model id or stored:NAME (its newest version; with a store); over REST a name or an id only
             * @default two-boxes
             */
            model: string;
            /** @constant */
            name: "box-recognition";
            /**
             * @description the planner
             * @default mi
             * @enum {string}
             */
            planner: "mi" | "mi-state" | "mi-greedy" | "random" | "pomdp" | "pomdp-tuned";
            /**
             * @description where the object is presented: a placement region of the scene (e.g. far), a comma list (trial i in the (i mod n)-th), or any; the belief starts from the model's prior for it
             * @default far
             */
            presented: string;
            /**
             * @description the sim world's scene: a name under data/scenes or a file
             * @default two-boxes
             */
            scene: string;
            /**
             * @description root seed; trial i uses a seed derived from it
             * @default 1
             */
            seed: number;
            /**
             * @description stop when max P(object) reaches this
             * @default 0.99
             */
            threshold: number;
            /**
             * @description number of trials
             * @default 100
             */
            trials: number;
            /**
             * @description model (sample the object model) | sim (physics, robot, camera)
             * @default model
             * @enum {string}
             */
            world: "model" | "sim";
        } | {
            /**
             * @description belief filter (exact is bayes by its other name)
             * @default bayes
             * @enum {string}
             */
            filter: "bayes" | "particles" | "exact";
            /** @constant */
            kind: "experiment";
            /**
             * @description the object model: a file, a name under data/models, a stored model id or stored:NAME (its newest version; with a store); over REST a name or an id only; it needs a PLACE program
             * @default mallet
             */
            model: string;
            /** @constant */
            name: "grasp-and-place";
            /**
             * @description the sim world's scene: a name under data/scenes or a file
             * @default mallet
             */
            scene: string;
            /**
             * @description root seed; trial i uses a seed derived from it
             * @default 1
             */
            seed: number;
            /**
             * @description runs, alternating the two presentations
             * @default 10
             */
            trials: number;
        } | {
            /**
             * @description presentations
             * @default 240
             */
            episodes: number;
            /** @constant */
            kind: "experiment";
            /** @description the learned model's name (default: SCENE-learned) */
            name: string;
            /**
             * @description the scene (its model file names the programs and objects)
             * @default two-boxes
             */
            scene: string;
            /**
             * @description root seed; trial i uses a seed derived from it
             * @default 1
             */
            seed: number;
            /**
             * @description skills per episode
             * @default 6
             */
            steps: number;
        } | {
            /**
             * @description belief filter (exact is bayes by its other name)
             * @default bayes
             * @enum {string}
             */
            filter: "bayes" | "particles" | "exact";
            /** @constant */
            kind: "experiment";
            /**
             * @description the object model: a file, a name under data/models, a stored model id or stored:NAME (its newest version; with a store); over REST a name or an id only; it needs a LIFT program
             * @default mallet
             */
            model: string;
            /** @constant */
            name: "mallet-lift";
            /**
             * @description the sim world's scene: a name under data/scenes or a file
             * @default mallet
             */
            scene: string;
            /**
             * @description root seed; trial i uses a seed derived from it
             * @default 1
             */
            seed: number;
        } | {
            /** @constant */
            kind: "experiment";
            /** @constant */
            name: "searchtrack";
            /**
             * @description presentations behind the reported search distribution
             * @default 50
             */
            presentations: number;
            /**
             * @description a scene with a pan/tilt head and motion_cues
             * @default mallet
             */
            scene: string;
            /**
             * @description root seed; trial i uses a seed derived from it
             * @default 1
             */
            seed: number;
            /**
             * @description learning trials behind the reported policy
             * @default 25
             */
            trials: number;
        } | {
            /**
             * @description belief filter (exact is bayes by its other name)
             * @default bayes
             * @enum {string}
             */
            filter: "bayes" | "particles" | "exact";
            /** @constant */
            kind: "experiment";
            /**
             * @description action budget with manual programs allowed
             * @default 10
             */
            manual_actions: number;
            /**
             * @description the object model: a file, a name under data/models, a stored model id or stored:NAME (its newest version; with a store); over REST a name or an id only
             * @default four-objects
             */
            model: string;
            /** @constant */
            name: "visual-recognition";
            /**
             * @description the sim world's scene: a name under data/scenes or a file
             * @default four-objects
             */
            scene: string;
            /**
             * @description root seed; trial i uses a seed derived from it
             * @default 1
             */
            seed: number;
            /**
             * @description stop when max P(object) reaches this
             * @default 0.99
             */
            threshold: number;
            /**
             * @description presentations per condition (balanced over the objects)
             * @default 140
             */
            trials: number;
            /**
             * @description action budget with visual programs only
             * @default 3
             */
            visual_actions: number;
        };
        /** @description One object's Aspect Transition Graph (Sec. 3.2): its aspects, and the transitions each action makes with probability at least min_probability */
        Atg: {
            /** @enum {string} */
            format: "aspectlab.atg/1";
            model: string;
            object: string;
            min_probability: number;
            nodes: {
                aspect: string;
                /** @description P(x) of this aspect for the object at reset */
                prior: number;
                /** @description the programs whose state reads + in this aspect (P(+|x) >= 0.5) */
                plus: string[];
                states: {
                    [key: string]: "+" | "-";
                };
                /** @description P(γ = + | x) of every program: what the aspect means, in full (Eq. 3.1) */
                p_plus: {
                    [key: string]: number;
                };
            }[];
            edges: {
                from: string;
                to: string;
                action: string;
                p: number;
            }[];
        };
        /** @description A stored trial's messages on the live channels, as a running task streamed them, timed by the world's clock (simulated time; one second per step in the model world). The dashboard writes them into an MCAP file. */
        TrialMessages: {
            trial_id: number;
            channels: {
                topic: string;
                schema_name: string;
                /** @enum {string} */
                schema_encoding: "jsonschema";
                /** @description the JSON Schema the live stream advertises for this channel */
                schema: Record<string, unknown>;
                /** @enum {string} */
                message_encoding: "json";
            }[];
            messages: {
                topic: string;
                time_ns: number;
                data: Record<string, unknown>;
            }[];
        };
        /** @description how a recognition or goal episode ended */
        RecognitionResult: {
            truth: string;
            recognized: string;
            confidence: number;
            correct: boolean;
            actions: number;
            /** @enum {string} */
            stop_reason: "recognized" | "goal_reached" | "budget_spent" | "cancelled" | "planner_done" | "deadline";
            /** @description the goal program state was observed */
            goal_reached: boolean;
            /** @description and the world really showed it */
            goal_true: boolean;
            /** @description the episode ended by recognising (belief threshold or the planner's RECOGNIZE), not by spending its budget: an undecided trial counts as wrong */
            decided: boolean;
        };
        /** @description an experiment of the registry as run and stored (aspectlab experiment NAME, or a task of kind experiment) */
        Experiment: {
            id: number;
            /** @description a sharded experiment's key, which its shards join it by (--experiment-key); null for one run whole */
            key: string | null;
            /** @description a sharded experiment's shards (aspectlab experiment NAME --shard I/N): which succeeded, run, failed or are missing, and the findings of those that succeeded, merged (the summary once all have); null for one run whole */
            shards: null | components["schemas"]["ExperimentShards"];
            name: string;
            /** @description every declared parameter, defaults filled in */
            parameters: Record<string, unknown>;
            status: components["schemas"]["RunStatus"];
            /** @description the findings as the experiment returns them (null until it ends); a recognition batch's carry accuracy with 95% Wilson intervals, the undecided rate, actions_histogram and the confusion matrix */
            summary: Record<string, unknown> | null;
            created_at: string;
            ended_at: string | null;
            /** @description trials stored under it */
            trials: number;
            links: {
                self: string;
                trials: string;
            };
        };
        ExperimentPage: {
            experiments: components["schemas"]["Experiment"][];
            next_page_token: string | null;
        };
        SweepList: {
            sweeps: {
                sweep: number;
                name: string;
                /** @enum {string} */
                engine: "local" | "slurm";
                created_at: string;
                tasks: number;
                /** @description tasks per state */
                counts: {
                    [key: string]: number;
                };
                finished: boolean;
                links: {
                    self: string;
                };
            }[];
        };
        /** @description a sweep of sharded experiments (app/sweep.hpp), as aspectlab sweep status --json prints it */
        Sweep: {
            sweep: number;
            name: string;
            /** @enum {string} */
            engine: "local" | "slurm";
            created_at: string;
            /** @description the Slurm job ids: the array job, then each resubmission */
            jobs: string[];
            tasks: {
                task: number;
                experiment: string;
                point: string;
                shard: string;
                key: string;
                /** @enum {string} */
                state: "not run" | "pending" | "starting" | "running" | "succeeded" | "failed" | "lost";
                /** @description the task's state in squeue, while it is queued */
                scheduler: string | null;
            }[];
            /** @description tasks per state */
            counts: {
                [key: string]: number;
            };
            finished: boolean;
            /** @description what the sweep's learn steps stored, one model per scene and seed (stored:NAME in its experiments) */
            models: {
                name: string;
                point: string;
                model_id: number | null;
            }[];
            experiments: {
                key: string;
                experiment: string;
                point: string;
                experiment_id: number | null;
                status: string | null;
                trials: number;
                shards: null | components["schemas"]["ExperimentShards"];
            }[];
        };
        /** @description which shards of a sharded experiment succeeded, run, failed or are missing, and the merge of those that succeeded */
        ExperimentShards: {
            count: number;
            succeeded: number[];
            running: number[];
            failed: {
                index: number;
                detail: string | null;
            }[];
            missing: number[];
            complete: boolean;
            findings: Record<string, unknown> | null;
        };
    };
    responses: {
        /** @description An error */
        Problem: {
            headers: {
                [name: string]: unknown;
            };
            content: {
                "application/problem+json": components["schemas"]["Problem"];
            };
        };
    };
    parameters: never;
    requestBodies: never;
    headers: never;
    pathItems: never;
}
export type $defs = Record<string, never>;
export interface operations {
    health: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody?: never;
        responses: {
            /** @description OK */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["Health"];
                };
            };
            400: components["responses"]["Problem"];
        };
    };
    openapi: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody?: never;
        responses: {
            /** @description The OpenAPI document */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": {
                        openapi: string;
                    };
                };
            };
        };
    };
    listScenarios: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody?: never;
        responses: {
            /** @description OK */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["ScenarioList"];
                };
            };
            400: components["responses"]["Problem"];
        };
    };
    listPlanners: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody?: never;
        responses: {
            /** @description OK */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["PlannerList"];
                };
            };
            400: components["responses"]["Problem"];
        };
    };
    listTasks: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody?: never;
        responses: {
            /** @description OK */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["TaskList"];
                };
            };
            400: components["responses"]["Problem"];
        };
    };
    createTask: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                "application/json": components["schemas"]["RecognizeRequest"] | components["schemas"]["ExperimentTaskRequest"];
            };
        };
        responses: {
            /** @description Accepted; poll the Location */
            202: {
                headers: {
                    /** @description /api/v1/tasks/{id} */
                    Location?: string;
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["Task"];
                };
            };
            400: components["responses"]["Problem"];
            413: components["responses"]["Problem"];
            415: components["responses"]["Problem"];
            422: components["responses"]["Problem"];
            /** @description the task queue is full (code queue_full); try again after Retry-After seconds */
            503: {
                headers: {
                    "Retry-After"?: number;
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    getTask: {
        parameters: {
            query?: never;
            header?: never;
            path: {
                id: number;
            };
            cookie?: never;
        };
        requestBody?: never;
        responses: {
            /** @description OK */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["Task"];
                };
            };
            404: components["responses"]["Problem"];
        };
    };
    cancelTask: {
        parameters: {
            query?: never;
            header?: never;
            path: {
                id: number;
            };
            cookie?: never;
        };
        requestBody?: never;
        responses: {
            /** @description Cancelled */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["Task"];
                };
            };
            /** @description Cancellation requested */
            202: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["Task"];
                };
            };
            404: components["responses"]["Problem"];
            409: components["responses"]["Problem"];
        };
    };
    listExperiments: {
        parameters: {
            query?: {
                page_size?: number;
                /** @description next_page_token of the previous page */
                page_token?: string;
                /** @description only experiments of this name (e.g. box-recognition) */
                name?: string;
            };
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody?: never;
        responses: {
            /** @description OK */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["ExperimentPage"];
                };
            };
            400: components["responses"]["Problem"];
        };
    };
    getExperiment: {
        parameters: {
            query?: never;
            header?: never;
            path: {
                id: number;
            };
            cookie?: never;
        };
        requestBody?: never;
        responses: {
            /** @description OK */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["Experiment"];
                };
            };
            404: components["responses"]["Problem"];
        };
    };
    listSweeps: {
        parameters: {
            query?: {
                limit?: number;
            };
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody?: never;
        responses: {
            /** @description OK */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["SweepList"];
                };
            };
            400: components["responses"]["Problem"];
        };
    };
    getSweep: {
        parameters: {
            query?: never;
            header?: never;
            path: {
                id: number;
            };
            cookie?: never;
        };
        requestBody?: never;
        responses: {
            /** @description OK */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["Sweep"];
                };
            };
            404: components["responses"]["Problem"];
        };
    };
    listTrials: {
        parameters: {
            query?: {
                page_size?: number;
                /** @description next_page_token of the previous page */
                page_token?: string;
                scenario?: string;
                planner?: string;
                status?: components["schemas"]["RunStatus"];
                experiment_id?: number;
            };
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody?: never;
        responses: {
            /** @description OK */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["TrialPage"];
                };
            };
            400: components["responses"]["Problem"];
        };
    };
    getTrial: {
        parameters: {
            query?: never;
            header?: never;
            path: {
                id: number;
            };
            cookie?: never;
        };
        requestBody?: never;
        responses: {
            /** @description OK */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["Trial"];
                };
            };
            404: components["responses"]["Problem"];
        };
    };
    getTrialSteps: {
        parameters: {
            query?: never;
            header?: never;
            path: {
                id: number;
            };
            cookie?: never;
        };
        requestBody?: never;
        responses: {
            /** @description OK */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["StepList"];
                };
            };
            404: components["responses"]["Problem"];
        };
    };
    getTrialMessages: {
        parameters: {
            query?: never;
            header?: never;
            path: {
                id: number;
            };
            cookie?: never;
        };
        requestBody?: never;
        responses: {
            /** @description OK */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["TrialMessages"];
                };
            };
            404: components["responses"]["Problem"];
        };
    };
    listModels: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody?: never;
        responses: {
            /** @description OK */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["ModelList"];
                };
            };
            400: components["responses"]["Problem"];
        };
    };
    getModel: {
        parameters: {
            query?: never;
            header?: never;
            path: {
                id: number;
            };
            cookie?: never;
        };
        requestBody?: never;
        responses: {
            /** @description OK */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["ModelVersion"];
                };
            };
            404: components["responses"]["Problem"];
        };
    };
    getModelAtg: {
        parameters: {
            query?: {
                /** @description the object (default: the model's first) */
                object?: string;
                /** @description edges below this probability (percent) are pruned */
                min_percent?: number;
            };
            header?: never;
            path: {
                id: number;
            };
            cookie?: never;
        };
        requestBody?: never;
        responses: {
            /** @description aspectlab.atg/1 */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["Atg"];
                };
            };
            400: components["responses"]["Problem"];
            404: components["responses"]["Problem"];
        };
    };
}
