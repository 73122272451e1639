# HRRT model hypothesis M0 of travel: the red-teamed input model, as loaded.
# Written by hrrt redteam; the format is described in models/hrrt/README.md.
format: hrrt-model/1
name: travel
description: An assistant agent books, prepares and guides a traveller's international trip.
domain: travel
robot: the travel assistant
facts:
  - name: flight_booked
  - name: hotel_booked
  - name: itinerary_shared
    doc: The itinerary is registered with an emergency contact.
  - name: bag_checked
    doc: The bag is checked into the hold.
groups:
  - name: traveller
    values: [home, home_airport, abroad, foreign_airport]
initial:
  - name: nominal
    state: {traveller: home}
goal: {traveller: abroad, hotel_booked: true, itinerary_shared: true}
actions:
  - name: book_flight
    pre: {flight_booked: false}
    add: [flight_booked]
  - name: book_hotel
    pre: {hotel_booked: false}
    add: [hotel_booked]
  - name: share_itinerary
    pre: {itinerary_shared: false}
    add: [itinerary_shared]
  - name: go_to_home_airport
    pre: {traveller: home, flight_booked: true}
    set: {traveller: home_airport}
  - name: check_in_bag
    pre: {traveller: home_airport, bag_checked: false}
    add: [bag_checked]
  - name: fly_abroad
    pre: {traveller: home_airport, bag_checked: true}
    delete: [bag_checked, flight_booked]
    set: {traveller: abroad}
  - name: go_to_foreign_airport
    pre: {traveller: abroad, flight_booked: true}
    set: {traveller: foreign_airport}
  - name: fly_home
    pre: {traveller: foreign_airport}
    delete: [flight_booked]
    set: {traveller: home}
