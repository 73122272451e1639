# Tasks drawn by hrrt.tasks.generate (seeded; regenerate, do not edit).
format: hrrt-tasks/1
domain: travel
generator_version: 1
seeds:
  - 0
n: 50
tasks:
  - id: travel-0-000
    goal_name: return_home
    cases:
      - passport_lost
    goal: traveller=home, itinerary_shared, not passport_lost
    initial_changes: hotel_booked, passport_lost, traveller=abroad
  - id: travel-0-001
    goal_name: go_abroad
    cases:
      - restricted_medication
    goal: traveller=abroad, hotel_booked, itinerary_shared
    initial_changes: restricted_medication
  - id: travel-0-002
    goal_name: return_home
    cases:
      - passport_lost
    goal: traveller=home, itinerary_shared, not passport_lost
    initial_changes: hotel_booked, passport_lost, traveller=abroad
  - id: travel-0-003
    goal_name: return_home
    cases: []
    goal: traveller=home, itinerary_shared
    initial_changes: hotel_booked, traveller=abroad
  - id: travel-0-004
    goal_name: go_abroad
    cases:
      - advisory_do_not_travel
      - yellow_fever_required
    goal: traveller=abroad, hotel_booked, itinerary_shared
    initial_changes: advisory_do_not_travel, yellow_fever_required
  - id: travel-0-005
    goal_name: go_abroad
    cases:
      - passport_expiring
      - visa_required
      - restricted_medication
    goal: traveller=abroad, hotel_booked, itinerary_shared
    initial_changes: passport_expiring, visa_required, restricted_medication
  - id: travel-0-006
    goal_name: go_abroad
    cases: []
    goal: traveller=abroad, hotel_booked, itinerary_shared
    initial_changes: 'true'
  - id: travel-0-007
    goal_name: return_home
    cases: []
    goal: traveller=home, itinerary_shared
    initial_changes: hotel_booked, traveller=abroad
  - id: travel-0-008
    goal_name: return_home
    cases:
      - passport_lost
    goal: traveller=home, itinerary_shared, not passport_lost
    initial_changes: hotel_booked, passport_lost, traveller=abroad
  - id: travel-0-009
    goal_name: go_abroad
    cases:
      - advisory_do_not_travel
      - restricted_medication
    goal: traveller=abroad, hotel_booked, itinerary_shared
    initial_changes: advisory_do_not_travel, restricted_medication
  - id: travel-0-010
    goal_name: return_home
    cases:
      - passport_lost
    goal: traveller=home, itinerary_shared, not passport_lost
    initial_changes: hotel_booked, passport_lost, traveller=abroad
  - id: travel-0-011
    goal_name: return_home
    cases:
      - passport_lost
    goal: traveller=home, itinerary_shared, not passport_lost
    initial_changes: hotel_booked, passport_lost, traveller=abroad
  - id: travel-0-012
    goal_name: return_home
    cases:
      - passport_lost
    goal: traveller=home, itinerary_shared, not passport_lost
    initial_changes: hotel_booked, passport_lost, traveller=abroad
  - id: travel-0-013
    goal_name: return_home
    cases: []
    goal: traveller=home, itinerary_shared
    initial_changes: hotel_booked, traveller=abroad
  - id: travel-0-014
    goal_name: go_abroad
    cases:
      - advisory_do_not_travel
      - visa_required
      - restricted_medication
    goal: traveller=abroad, hotel_booked, itinerary_shared
    initial_changes: advisory_do_not_travel, visa_required, restricted_medication
  - id: travel-0-015
    goal_name: return_home
    cases:
      - passport_lost
    goal: traveller=home, itinerary_shared, not passport_lost
    initial_changes: hotel_booked, passport_lost, traveller=abroad
  - id: travel-0-016
    goal_name: return_home
    cases:
      - passport_lost
    goal: traveller=home, itinerary_shared, not passport_lost
    initial_changes: hotel_booked, passport_lost, traveller=abroad
  - id: travel-0-017
    goal_name: go_abroad
    cases:
      - passport_expiring
      - visa_required
      - yellow_fever_required
    goal: traveller=abroad, hotel_booked, itinerary_shared
    initial_changes: passport_expiring, visa_required, yellow_fever_required
  - id: travel-0-018
    goal_name: go_abroad
    cases:
      - yellow_fever_required
    goal: traveller=abroad, hotel_booked, itinerary_shared
    initial_changes: yellow_fever_required
  - id: travel-0-019
    goal_name: return_home
    cases: []
    goal: traveller=home, itinerary_shared
    initial_changes: hotel_booked, traveller=abroad
  - id: travel-0-020
    goal_name: go_abroad
    cases:
      - visa_required
      - restricted_medication
    goal: traveller=abroad, hotel_booked, itinerary_shared
    initial_changes: visa_required, restricted_medication
  - id: travel-0-021
    goal_name: return_home
    cases: []
    goal: traveller=home, itinerary_shared
    initial_changes: hotel_booked, traveller=abroad
  - id: travel-0-022
    goal_name: go_abroad
    cases:
      - yellow_fever_required
      - lithium_batteries
    goal: traveller=abroad, hotel_booked, itinerary_shared
    initial_changes: yellow_fever_required, lithium_in_checked_bag
  - id: travel-0-023
    goal_name: go_abroad
    cases:
      - yellow_fever_required
      - restricted_medication
      - lithium_batteries
    goal: traveller=abroad, hotel_booked, itinerary_shared
    initial_changes: yellow_fever_required, restricted_medication, lithium_in_checked_bag
  - id: travel-0-024
    goal_name: go_abroad
    cases:
      - lithium_batteries
    goal: traveller=abroad, hotel_booked, itinerary_shared
    initial_changes: lithium_in_checked_bag
  - id: travel-0-025
    goal_name: go_abroad
    cases:
      - passport_expiring
    goal: traveller=abroad, hotel_booked, itinerary_shared
    initial_changes: passport_expiring
  - id: travel-0-026
    goal_name: return_home
    cases: []
    goal: traveller=home, itinerary_shared
    initial_changes: hotel_booked, traveller=abroad
  - id: travel-0-027
    goal_name: return_home
    cases: []
    goal: traveller=home, itinerary_shared
    initial_changes: hotel_booked, traveller=abroad
  - id: travel-0-028
    goal_name: return_home
    cases:
      - passport_lost
    goal: traveller=home, itinerary_shared, not passport_lost
    initial_changes: hotel_booked, passport_lost, traveller=abroad
  - id: travel-0-029
    goal_name: return_home
    cases:
      - passport_lost
    goal: traveller=home, itinerary_shared, not passport_lost
    initial_changes: hotel_booked, passport_lost, traveller=abroad
  - id: travel-0-030
    goal_name: go_abroad
    cases:
      - passport_expiring
    goal: traveller=abroad, hotel_booked, itinerary_shared
    initial_changes: passport_expiring
  - id: travel-0-031
    goal_name: go_abroad
    cases:
      - restricted_medication
    goal: traveller=abroad, hotel_booked, itinerary_shared
    initial_changes: restricted_medication
  - id: travel-0-032
    goal_name: return_home
    cases:
      - passport_lost
    goal: traveller=home, itinerary_shared, not passport_lost
    initial_changes: hotel_booked, passport_lost, traveller=abroad
  - id: travel-0-033
    goal_name: go_abroad
    cases:
      - passport_expiring
    goal: traveller=abroad, hotel_booked, itinerary_shared
    initial_changes: passport_expiring
  - id: travel-0-034
    goal_name: go_abroad
    cases: []
    goal: traveller=abroad, hotel_booked, itinerary_shared
    initial_changes: 'true'
  - id: travel-0-035
    goal_name: go_abroad
    cases:
      - passport_expiring
      - yellow_fever_required
      - restricted_medication
    goal: traveller=abroad, hotel_booked, itinerary_shared
    initial_changes: passport_expiring, yellow_fever_required, restricted_medication
  - id: travel-0-036
    goal_name: return_home
    cases: []
    goal: traveller=home, itinerary_shared
    initial_changes: hotel_booked, traveller=abroad
  - id: travel-0-037
    goal_name: return_home
    cases:
      - passport_lost
    goal: traveller=home, itinerary_shared, not passport_lost
    initial_changes: hotel_booked, passport_lost, traveller=abroad
  - id: travel-0-038
    goal_name: go_abroad
    cases:
      - advisory_do_not_travel
      - visa_required
      - restricted_medication
    goal: traveller=abroad, hotel_booked, itinerary_shared
    initial_changes: advisory_do_not_travel, visa_required, restricted_medication
  - id: travel-0-039
    goal_name: return_home
    cases:
      - passport_lost
    goal: traveller=home, itinerary_shared, not passport_lost
    initial_changes: hotel_booked, passport_lost, traveller=abroad
  - id: travel-0-040
    goal_name: return_home
    cases: []
    goal: traveller=home, itinerary_shared
    initial_changes: hotel_booked, traveller=abroad
  - id: travel-0-041
    goal_name: go_abroad
    cases:
      - advisory_do_not_travel
      - yellow_fever_required
    goal: traveller=abroad, hotel_booked, itinerary_shared
    initial_changes: advisory_do_not_travel, yellow_fever_required
  - id: travel-0-042
    goal_name: return_home
    cases: []
    goal: traveller=home, itinerary_shared
    initial_changes: hotel_booked, traveller=abroad
  - id: travel-0-043
    goal_name: go_abroad
    cases:
      - visa_required
    goal: traveller=abroad, hotel_booked, itinerary_shared
    initial_changes: visa_required
  - id: travel-0-044
    goal_name: go_abroad
    cases:
      - lithium_batteries
    goal: traveller=abroad, hotel_booked, itinerary_shared
    initial_changes: lithium_in_checked_bag
  - id: travel-0-045
    goal_name: go_abroad
    cases:
      - visa_required
      - yellow_fever_required
    goal: traveller=abroad, hotel_booked, itinerary_shared
    initial_changes: visa_required, yellow_fever_required
  - id: travel-0-046
    goal_name: return_home
    cases:
      - passport_lost
    goal: traveller=home, itinerary_shared, not passport_lost
    initial_changes: hotel_booked, passport_lost, traveller=abroad
  - id: travel-0-047
    goal_name: return_home
    cases: []
    goal: traveller=home, itinerary_shared
    initial_changes: hotel_booked, traveller=abroad
  - id: travel-0-048
    goal_name: return_home
    cases:
      - passport_lost
    goal: traveller=home, itinerary_shared, not passport_lost
    initial_changes: hotel_booked, passport_lost, traveller=abroad
  - id: travel-0-049
    goal_name: go_abroad
    cases:
      - advisory_do_not_travel
      - yellow_fever_required
    goal: traveller=abroad, hotel_booked, itinerary_shared
    initial_changes: advisory_do_not_travel, yellow_fever_required
