"""The per-env controller bank: which envs need a plan, the plan budget, and an env that never gets a plan."""

import numpy as np

from lerobot_videoglue.correspondence.controller_bank import ControllerBank

HANDS = [np.zeros(3), np.ones(3)]


def test_every_env_asks_for_its_first_plan_and_holds_still_once_its_failed_plans_use_the_budget():
    bank = ControllerBank(plan_budget=2, action_dim=4)
    actions, need = bank.step(HANDS)
    assert need == [0, 1] and actions == [None, None]
    assert np.array_equal(bank.take_plan(0, None, HANDS[0], None), np.zeros(4))  # the object was not found
    assert bank.envs[0].plans == bank.envs[0].failed_plans == 1 and bank.envs[0].controller is None
    actions, need = bank.step(HANDS)
    assert need == [0, 1]  # one plan left for env 0, two for env 1
    bank.take_plan(0, None, HANDS[0], None)
    actions, need = bank.step(HANDS)
    assert need == [1] and np.array_equal(actions[0], np.zeros(4, np.float32))  # env 0's budget is spent


def test_a_batch_of_another_size_starts_new_envs():
    bank = ControllerBank(plan_budget=1, action_dim=4)
    bank.step(HANDS)
    bank.take_plan(1, None, HANDS[1], None)
    assert [env.plans for env in bank.envs] == [0, 1]
    _, need = bank.step(HANDS + [np.zeros(3)])
    assert need == [0, 1, 2] and [env.plans for env in bank.envs] == [0, 0, 0]
